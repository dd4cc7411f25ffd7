#include "gpipm_sim/ycb_catalog.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "gpipm_sim/mesh_io.hpp"
#include "gpipm_sim/parametric_models.hpp"

namespace gpipm::sim {

std::vector<YcbObject> read_ycb_catalog(const std::string& directory) {
  const std::string path = (std::filesystem::path(directory) / "categories.csv").string();
  std::ifstream in(path);
  if (!in) throw MeshError(path, "", "cannot open the YCB category table");
  std::vector<YcbObject> objects;
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty() || line == 1) continue;  // the header "ycb_id,category"
    const auto comma = text.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == text.size()) {
      throw MeshError(path, std::to_string(line), "expected 'ycb_id,category', got '" + text + "'");
    }
    YcbObject o;
    o.id = text.substr(0, comma);
    o.category = text.substr(comma + 1);
    if (!is_model_category(o.category)) {
      throw MeshError(path, std::to_string(line), "unknown category '" + o.category + "' for " + o.id);
    }
    o.mesh_path = (std::filesystem::path(directory) / (o.id + ".ply")).string();
    objects.push_back(o);
  }
  if (objects.empty()) throw MeshError(path, "", "no objects listed");
  return objects;
}

std::string ycb_directory(const std::string& fallback_data_dir) {
  const char* d = std::getenv("GPIPM_DATA");
  const std::string data = d && *d ? d : fallback_data_dir;
  return (std::filesystem::path(data) / "models" / "ycb").string();
}

}  // namespace gpipm::sim
