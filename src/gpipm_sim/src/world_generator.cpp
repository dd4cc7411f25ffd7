#include "gpipm_sim/world_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "gpipm_sim/random.hpp"
#include "gpipm_sim/stable_poses.hpp"
#include "gpipm_sim/world_yaml.hpp"
#include "gpipm_sim/ycb_catalog.hpp"

namespace gpipm::sim {

namespace {

std::string pick_category(const CategoryMix& mix, Random& random) {
  double total = 0;
  for (const auto& [name, weight] : mix) total += weight;
  double r = random.uniform(0.0, total);
  for (const auto& [name, weight] : mix) {
    if (r < weight) return name;
    r -= weight;
  }
  return mix.rbegin()->first;
}

const StablePose& pick_pose(const std::vector<StablePose>& poses, Random& random) {
  double r = random.uniform();
  for (const auto& p : poses) {
    if (r < p.probability) return p;
    r -= p.probability;
  }
  return poses.back();
}

// The smallest gap from `outline` to any placed object (infinity when there is none).
double nearest_gap(const Polygon2& outline, const std::vector<Polygon2>& placed) {
  double gap = std::numeric_limits<double>::infinity();
  for (const auto& p : placed) gap = std::min(gap, polygon_gap(p, outline));
  return gap;
}

// The mix with every built-in category at weight 1 when empty; throws for unknown categories and bad weights.
CategoryMix checked_mix(const CategoryMix& mix_in, int n_objects) {
  if (n_objects < 0) throw WorldError("generate_world: n_objects must be >= 0, got " + std::to_string(n_objects));
  CategoryMix mix = mix_in;
  if (mix.empty()) {
    for (const auto& c : model_categories()) mix[c] = 1.0;
  }
  for (const auto& [name, weight] : mix) {
    if (!is_model_category(name)) {
      std::string known;
      for (const auto& c : model_categories()) known += " " + c;
      throw WorldError("generate_world: unknown category '" + name + "' in the mix (known:" + known + ")");
    }
    if (!(weight >= 0) || !std::isfinite(weight)) {
      throw WorldError("generate_world: weight of '" + name + "' must be >= 0");
    }
  }
  double total_weight = 0;
  for (const auto& kv : mix) total_weight += kv.second;
  if (n_objects > 0 && total_weight <= 0) throw WorldError("generate_world: every category weight is zero");
  return mix;
}

// Object k's model: a YCB mesh of the category (with the share options.ycb_share) or a random instance.
WorldObject choose_object(int k, uint64_t seed, const std::string& category, const std::vector<YcbObject>& ycb,
                          const WorldGeneratorOptions& options, Random& random) {
  WorldObject object;
  object.id = k + 1;
  std::vector<const YcbObject*> from_ycb;
  for (const auto& y : ycb) {
    if (y.category == category) from_ycb.push_back(&y);
  }
  const double use_ycb = random.uniform();
  if (!from_ycb.empty() && use_ycb < options.ycb_share) {
    const YcbObject& y = *from_ycb[static_cast<std::size_t>(random.uniform_int(0, int(from_ycb.size()) - 1))];
    object.model.category = category;
    const auto& palette = category_palette(category);
    object.model.colour = palette[static_cast<std::size_t>(random.uniform_int(0, int(palette.size()) - 1))];
    object.mesh_file = y.mesh_path;
  } else {
    object.model = random_instance(category, derive_seed(seed, static_cast<uint64_t>(k)));
  }
  prepare(object);
  return object;
}

// The model's own base: the stable pose whose support normal is closest to the model's -z (null: none near it).
const StablePose* model_base(const std::vector<StablePose>& poses) {
  const StablePose* base = nullptr;
  for (const auto& p : poses) {
    if (p.support_normal.z() < -0.95 && (!base || p.support_normal.z() < base->support_normal.z())) base = &p;
  }
  return base;
}

// Where the objects go: the table, the placement region and what is already on it.
struct Placement {
  const World& world;
  const WorldGeneratorOptions& options;
  Eigen::Vector2d table_half, region;
  std::vector<Polygon2> placed;  // footprints of world.objects
};

// Slides out from a random placed object along a random direction until the gap to it is small but positive: such
// objects touch or hide each other.
Eigen::Vector2d close_position(const Placement& at, const WorldObject& object, const StablePose& pose, double yaw,
                               Random& random) {
  const std::size_t neighbour = static_cast<std::size_t>(random.uniform_int(0, int(at.placed.size()) - 1));
  const Eigen::Vector2d centre = at.world.objects[neighbour].pose.translation().head<2>();
  const double angle = random.uniform(-M_PI, M_PI);
  const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
  const double wanted = random.uniform(at.options.close_gap_min, at.options.close_gap_max);
  double lo = 0.0, hi = 0.6;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Eigen::Isometry3d trial =
        resting_pose(*object.mesh, pose.rotation, yaw, centre + mid * direction, at.world.table.height);
    const double gap = polygon_gap(at.placed[neighbour], footprint(*object.hull, trial));
    (gap < wanted ? lo : hi) = mid;
  }
  return centre + hi * direction;
}

// One try at a pose and a place; true when the object fits (its pose is then set and its footprint placed).
bool try_place(Placement& at, WorldObject& object, const StablePose& pose, bool close, Random& random) {
  const double yaw = random.uniform(-M_PI, M_PI);
  Eigen::Vector2d xy;
  if (close) {
    xy = close_position(at, object, pose, yaw, random);
  } else {
    xy = {random.uniform(-at.region.x(), at.region.x()), random.uniform(-at.region.y(), at.region.y())};
  }
  const WorldGeneratorOptions& options = at.options;
  const Eigen::Isometry3d trial = resting_pose(*object.mesh, pose.rotation, yaw, xy, at.world.table.height);
  const Polygon2 outline = footprint(*object.hull, trial);
  if (margin_inside_rectangle(outline, at.table_half) < options.edge_margin * (close ? 0.5 : 1.0)) return false;
  if (std::abs(xy.x()) > at.region.x() + 0.1 || std::abs(xy.y()) > at.region.y() + 0.1) return false;
  const double gap = nearest_gap(outline, at.placed);
  if (gap < (close ? options.close_gap_min * 0.5 : options.clearance)) return false;
  object.pose = trial;  // only kept when the object is placed
  if (options.view && !options.view->sees(object)) return false;
  at.placed.push_back(outline);
  return true;
}

// Puts the object on the table in one of its stable poses (its base with the share options.upright_share, some
// close to another); throws WorldError when options.attempts tries find no place.
void place_object(Placement& at, WorldObject& object, const std::string& category, int n_objects, Random& random) {
  const auto poses = stable_poses(*object.mesh, {1e-4, 2e-3, 0.01});
  if (poses.empty()) throw WorldError("generate_world: object " + std::to_string(object.id) + " (" + category +
                                      ") has no stable pose");
  const StablePose* base = model_base(poses);
  const WorldGeneratorOptions& options = at.options;
  const bool upright = base && random.uniform() < options.upright_share;
  const bool close = !at.placed.empty() && random.uniform() < options.close_fraction;
  for (int attempt = 0; attempt < options.attempts; ++attempt) {
    const StablePose& pose = upright ? *base : pick_pose(poses, random);
    if (try_place(at, object, pose, close, random)) return;
  }
  std::ostringstream s;
  s << "generate_world(seed " << at.world.seed << "): could not place object " << object.id << " of " << n_objects
    << " (" << category << ") on the " << at.world.table.size.x() << " x " << at.world.table.size.y()
    << " m table after " << options.attempts << " tries" << (options.view ? ", in the camera's view" : "")
    << "; use fewer objects or a bigger table";
  throw WorldError(s.str());
}

}  // namespace

World generate_world(uint64_t seed, int n_objects, const CategoryMix& mix_in, const WorldGeneratorOptions& options) {
  const CategoryMix mix = checked_mix(mix_in, n_objects);
  std::vector<YcbObject> ycb;
  if (options.ycb_share > 0) ycb = read_ycb_catalog(options.ycb_directory);
  World world;
  world.seed = seed;
  world.name = "generated_" + std::to_string(seed);
  world.table = options.table;
  Random random(seed);
  const Eigen::Vector2d table_half = 0.5 * world.table.size;
  const Eigen::Vector2d region = options.placement_half_size.x() > 0
                                     ? options.placement_half_size.cwiseMin(table_half)
                                     : Eigen::Vector2d(table_half - Eigen::Vector2d::Constant(options.edge_margin));
  Placement at{world, options, table_half, region, {}};
  for (int k = 0; k < n_objects; ++k) {
    const std::string category = pick_category(mix, random);
    WorldObject object = choose_object(k, seed, category, ycb, options, random);
    place_object(at, object, category, n_objects, random);
    world.objects.push_back(std::move(object));
  }
  return world;
}

}  // namespace gpipm::sim
