#include "gpipm_interfaces/type_names.hpp"

namespace gpipm_interfaces {

std::string dds_type_name(const std::string& ros_name) {
  const std::size_t a = ros_name.find('/');
  const std::size_t b = ros_name.rfind('/');
  if (a == std::string::npos || a == b || ros_name.find(':') != std::string::npos) return ros_name;
  return ros_name.substr(0, a) + "::" + ros_name.substr(a + 1, b - a - 1) + "::dds_::" + ros_name.substr(b + 1) +
         "_";
}

std::string ros_type_name(const std::string& dds_name) {
  const std::string marker = "::dds_::";
  const std::size_t m = dds_name.find(marker);
  const std::size_t a = dds_name.find("::");
  if (m == std::string::npos || a == m || dds_name.empty() || dds_name.back() != '_') return dds_name;
  return dds_name.substr(0, a) + "/" + dds_name.substr(a + 2, m - a - 2) + "/" +
         dds_name.substr(m + marker.size(), dds_name.size() - m - marker.size() - 1);
}

}  // namespace gpipm_interfaces
