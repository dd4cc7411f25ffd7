#include "gpipm_sorting/category_sizes.hpp"

#include <algorithm>
#include <functional>

#include "gpipm_sim/parametric_models.hpp"
#include "gpipm_sim/triangle_mesh.hpp"
#include "gpipm_sim/world.hpp"
#include "gpipm_sim/ycb_catalog.hpp"

namespace gpipm::sorting {

Eigen::Vector3d sorted_extents(Eigen::Vector3d extents) {
  std::sort(extents.data(), extents.data() + 3, std::greater<double>());
  return extents;
}

void CategorySizes::add(const std::string& category, const Eigen::Vector3d& e) {
  const auto it = ranges_.find(category);
  if (it == ranges_.end()) {
    ranges_[category] = {e, e};
    return;
  }
  it->second.min = it->second.min.cwiseMin(e);
  it->second.max = it->second.max.cwiseMax(e);
}

const SizeRange* CategorySizes::find(const std::string& category) const {
  const auto it = ranges_.find(category);
  return it == ranges_.end() ? nullptr : &it->second;
}

SizeJudgement CategorySizes::judge(const std::string& category, const Eigen::Vector3d& e) const {
  const SizeRange* r = find(category);
  if (!r || e.isZero()) return {};
  SizeJudgement j;
  for (int k = 0; k < 3; ++k) j.oversize = std::max(j.oversize, e(k) / std::max(r->max(k), 1e-3));
  j.undersize = e(0) / std::max(r->min(0), 1e-3);
  return j;
}

namespace {

Eigen::Vector3d sorted_mesh_extents(const sim::WorldObject& object) {
  return sorted_extents(sim::bounds(*object.mesh).size());
}

}  // namespace

CategorySizes measure_simulated_sizes(const std::vector<std::string>& categories, const std::string& ycb_directory,
                                      int samples) {
  CategorySizes sizes;
  for (const std::string& c : categories) {
    if (!sim::is_model_category(c)) continue;  // an open set's "unknown" has no size
    for (int i = 0; i < samples; ++i) {
      sim::WorldObject o;
      o.model = sim::random_instance(c, 1000 + static_cast<uint64_t>(i));
      sim::prepare(o);
      sizes.add(c, sorted_mesh_extents(o));
    }
  }
  if (ycb_directory.empty()) return sizes;
  for (const sim::YcbObject& y : sim::read_ycb_catalog(ycb_directory)) {
    if (std::find(categories.begin(), categories.end(), y.category) == categories.end()) continue;
    sim::WorldObject o;
    o.model.category = y.category;
    o.mesh_file = y.mesh_path;
    sim::prepare(o);
    sizes.add(y.category, sorted_mesh_extents(o));
  }
  return sizes;
}

}  // namespace gpipm::sorting
