#pragma once
// Objects and the cloud they are drawn on must belong together: every index inside the cloud.
#include <cstddef>
#include <string>
#include <vector>

#include "gpipm_viz/semantic_cloud.hpp"

namespace gpipm::viz::detail {

// Throws std::out_of_range "<where>: object <k> ('<category>') has point index <i> outside the cloud of <n>
// points" for the first offending index.
void check_indices(const std::vector<LabelledObject>& objects, std::size_t cloud_size, const std::string& where);

}  // namespace gpipm::viz::detail
