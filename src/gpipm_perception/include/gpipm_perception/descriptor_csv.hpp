#pragma once
// The descriptor CSV `gpipm sim dataset` and `gpipm learn dataset` write and `gpipm learn` reads: a header
// w0,..,w(K-1),label,group and one row per described object. Written in one place so both stay the same format.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace gpipm::perception {

struct DescriptorRow {
  Eigen::VectorXf code;  // the codebook's words
  std::string label, group;
};

// Throws std::runtime_error naming `option` and `path` when the file cannot be written.
void write_descriptor_csv(const std::string& path, const std::string& option, int words,
                          const std::vector<DescriptorRow>& rows);

}  // namespace gpipm::perception
