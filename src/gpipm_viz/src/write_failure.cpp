#include "write_failure.hpp"

#include <filesystem>
#include <system_error>

namespace gpipm::viz::detail {

std::string write_failure(const std::string& what, const std::string& path, const std::string& detail) {
  namespace fs = std::filesystem;
  std::string message = "cannot write " + what + " '" + path + "'";
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    message += ": directory '" + parent.string() + "' does not exist";
  else if (fs::is_directory(path, ec))
    message += ": it is a directory";
  else if (!detail.empty())
    message += ": " + detail;
  return message;
}

}  // namespace gpipm::viz::detail
