#include "gpipm_perception/descriptor_csv.hpp"

#include <fstream>
#include <stdexcept>

namespace gpipm::perception {

void write_descriptor_csv(const std::string& path, const std::string& option, int words,
                          const std::vector<DescriptorRow>& rows) {
  std::ofstream csv(path);
  if (!csv) throw std::runtime_error(option + " " + path + ": cannot write the file");
  for (int w = 0; w < words; ++w) csv << "w" << w << ",";
  csv << "label,group\n";
  for (const DescriptorRow& r : rows) {
    for (Eigen::Index w = 0; w < r.code.size(); ++w) csv << r.code[w] << ",";
    csv << r.label << "," << r.group << "\n";
  }
  if (!csv.flush()) throw std::runtime_error(option + " " + path + ": writing failed");
}

}  // namespace gpipm::perception
