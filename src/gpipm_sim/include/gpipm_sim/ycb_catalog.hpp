#pragma once
// The YCB object set in shared/data/models/ycb: categories.csv maps each mesh to a model category.
#include <string>
#include <vector>

namespace gpipm::sim {

struct YcbObject {
  std::string id;        // e.g. "025_mug"
  std::string category;  // e.g. "mug", one of model_categories()
  std::string mesh_path; // <dir>/<id>.ply
};

// Throws MeshError naming the file and line for a missing file, a malformed row or an unknown category.
std::vector<YcbObject> read_ycb_catalog(const std::string& directory);

// $GPIPM_DATA/models/ycb when GPIPM_DATA is set, else `fallback_data_dir`/models/ycb.
std::string ycb_directory(const std::string& fallback_data_dir = "../shared/data");

}  // namespace gpipm::sim
