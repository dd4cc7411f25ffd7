#include "index_check.hpp"

#include <stdexcept>

namespace gpipm::viz::detail {

void check_indices(const std::vector<LabelledObject>& objects, std::size_t cloud_size, const std::string& where) {
  for (std::size_t k = 0; k < objects.size(); ++k)
    for (const int i : objects[k].indices)
      if (i < 0 || static_cast<std::size_t>(i) >= cloud_size)
        throw std::out_of_range(where + ": object " + std::to_string(k) + " ('" + objects[k].category +
                                "') has point index " + std::to_string(i) + " outside the cloud of " +
                                std::to_string(cloud_size) + " points");
}

}  // namespace gpipm::viz::detail
