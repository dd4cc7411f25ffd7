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

// How one object is placed: anywhere, next to a placed one, or behind one as the camera sees it; and whether
// part of it may be (partial: must be) out of the camera's view.
enum class Spot { anywhere, close, behind };
struct Plan {
  Spot spot = Spot::anywhere;
  bool partly_visible = false;
  bool partial = false;
};

// Slides out from placed object `neighbour` along `direction` until the gap to it is `wanted`: small but positive,
// so that the two touch or one hides the other.
Eigen::Vector2d slide_out(const Placement& at, const WorldObject& object, const StablePose& pose, double yaw,
                          std::size_t neighbour, const Eigen::Vector2d& direction, double wanted) {
  const Eigen::Vector2d centre = at.world.objects[neighbour].pose.translation().head<2>();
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

std::size_t random_neighbour(const Placement& at, Random& random) {
  return static_cast<std::size_t>(random.uniform_int(0, int(at.placed.size()) - 1));
}

// Next to a random placed object, in a random direction.
Eigen::Vector2d close_position(const Placement& at, const WorldObject& object, const StablePose& pose, double yaw,
                               Random& random) {
  const std::size_t neighbour = random_neighbour(at, random);
  const double angle = random.uniform(-M_PI, M_PI);
  const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
  const double wanted = random.uniform(at.options.close_gap_min, at.options.close_gap_max);
  return slide_out(at, object, pose, yaw, neighbour, direction, wanted);
}

// Behind a random placed object: away from the camera along its ground direction through that object (give or
// take behind_spread_degrees), so the front one stands between the camera and this one.
Eigen::Vector2d behind_position(const Placement& at, const WorldObject& object, const StablePose& pose, double yaw,
                                Random& random) {
  const WorldGeneratorOptions& options = at.options;
  const std::size_t neighbour = random_neighbour(at, random);
  Eigen::Vector2d away = at.world.objects[neighbour].pose.translation().head<2>() - options.view->ground_position();
  if (away.norm() < 1e-6) away = options.view->world_T_camera.linear().col(2).head<2>();  // right below the camera
  const double spread = options.behind_spread_degrees * M_PI / 180.0;
  const double angle = std::atan2(away.y(), away.x()) + random.uniform(-spread, spread);
  const double wanted = random.uniform(options.behind_gap_min, options.behind_gap_max);
  return slide_out(at, object, pose, yaw, neighbour, {std::cos(angle), std::sin(angle)}, wanted);
}

// The camera accepts the object where it stands: whole, or with the plan's share of its hull in the image.
bool in_view(const WorldGeneratorOptions& options, const WorldObject& object, const Plan& plan) {
  if (!options.view) return true;
  if (plan.partly_visible) {
    const double seen = options.view->visible_fraction(object);
    return seen >= options.min_visible_fraction && (!plan.partial || seen < 1.0);
  }
  return options.view->sees(object);
}

// One try at a pose and a place; true when the object fits (its pose is then set and its footprint placed).
bool try_place(Placement& at, WorldObject& object, const StablePose& pose, const Plan& plan, Random& random) {
  const double yaw = random.uniform(-M_PI, M_PI);
  Eigen::Vector2d xy;
  if (plan.spot == Spot::close) {
    xy = close_position(at, object, pose, yaw, random);
  } else if (plan.spot == Spot::behind) {
    xy = behind_position(at, object, pose, yaw, random);
  } else {
    xy = {random.uniform(-at.region.x(), at.region.x()), random.uniform(-at.region.y(), at.region.y())};
  }
  const WorldGeneratorOptions& options = at.options;
  const bool next_to = plan.spot != Spot::anywhere;
  const Eigen::Isometry3d trial = resting_pose(*object.mesh, pose.rotation, yaw, xy, at.world.table.height);
  const Polygon2 outline = footprint(*object.hull, trial);
  if (margin_inside_rectangle(outline, at.table_half) < options.edge_margin * (next_to ? 0.5 : 1.0)) return false;
  if (std::abs(xy.x()) > at.region.x() + 0.1 || std::abs(xy.y()) > at.region.y() + 0.1) return false;
  const double gap = nearest_gap(outline, at.placed);
  const double least_gap = plan.spot == Spot::close    ? options.close_gap_min * 0.5
                           : plan.spot == Spot::behind ? std::min(options.close_gap_min, options.behind_gap_min) * 0.5
                                                       : options.clearance;
  if (gap < least_gap) return false;
  object.pose = trial;  // only kept when the object is placed
  if (!in_view(options, object, plan)) return false;
  at.placed.push_back(outline);
  return true;
}

// Draws how the next object is placed. An option at 0 draws nothing, so the worlds of before it stay the same.
Plan draw_plan(const Placement& at, Random& random) {
  const WorldGeneratorOptions& options = at.options;
  Plan plan;
  const bool first = at.placed.empty();
  if (!first && random.uniform() < options.close_fraction) plan.spot = Spot::close;
  if (!first && options.behind_fraction > 0 && random.uniform() < options.behind_fraction) plan.spot = Spot::behind;
  plan.partly_visible = options.partly_visible_share > 0 && random.uniform() < options.partly_visible_share;
  plan.partial = plan.partly_visible;
  return plan;
}

// The plan for the second half of the tries: a spot behind another, or an object partly out of view, may not
// exist (the front object at the far edge, a small table); the object then goes anywhere, and may be seen whole.
Plan relaxed(Plan plan) {
  if (plan.spot == Spot::behind) plan.spot = Spot::anywhere;
  plan.partial = false;
  return plan;
}

// Puts the object on the table in one of its stable poses (its base with the share options.upright_share, some
// close to another); throws PlacementError when options.attempts tries find no place.
void place_object(Placement& at, WorldObject& object, const std::string& category, int n_objects, Random& random) {
  const auto poses = stable_poses(*object.mesh, {1e-4, 2e-3, 0.01});
  if (poses.empty()) throw WorldError("generate_world: object " + std::to_string(object.id) + " (" + category +
                                      ") has no stable pose");
  const StablePose* base = model_base(poses);
  const WorldGeneratorOptions& options = at.options;
  const bool upright = base && random.uniform() < options.upright_share;
  const Plan plan = draw_plan(at, random), fallback = relaxed(plan);
  for (int attempt = 0; attempt < options.attempts; ++attempt) {
    const StablePose& pose = upright ? *base : pick_pose(poses, random);
    if (try_place(at, object, pose, 2 * attempt < options.attempts ? plan : fallback, random)) return;
  }
  std::ostringstream s;
  s << "generate_world(seed " << at.world.seed << "): could not place object " << object.id << " of " << n_objects
    << " (" << category << ") on the " << at.world.table.size.x() << " x " << at.world.table.size.y()
    << " m table after " << options.attempts << " tries" << (options.view ? ", in the camera's view" : "")
    << "; use fewer objects or a bigger table";
  throw PlacementError(s.str(), object.id, category);
}

// Throws WorldError naming the first option out of range.
void check_options(const WorldGeneratorOptions& o) {
  auto share = [](double v, const char* name) {
    if (!(v >= 0 && v <= 1)) throw WorldError(std::string("generate_world: option ") + name +
                                              " must be in [0, 1], got " + std::to_string(v));
  };
  share(o.close_fraction, "close_fraction");
  share(o.behind_fraction, "behind_fraction");
  share(o.partly_visible_share, "partly_visible_share");
  if (!(o.min_visible_fraction > 0 && o.min_visible_fraction <= 1))
    throw WorldError("generate_world: option min_visible_fraction must be in (0, 1], got " +
                     std::to_string(o.min_visible_fraction));
  if (!(o.behind_gap_min > 0 && o.behind_gap_min <= o.behind_gap_max))
    throw WorldError("generate_world: options behind_gap_min and behind_gap_max must satisfy 0 < min <= max");
  if (o.behind_fraction > 0 && !o.view)
    throw WorldError("generate_world: option behind_fraction needs options.view (the camera 'behind' is seen from)");
}

}  // namespace

World generate_world(uint64_t seed, int n_objects, const CategoryMix& mix_in, const WorldGeneratorOptions& options) {
  const CategoryMix mix = checked_mix(mix_in, n_objects);
  check_options(options);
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
