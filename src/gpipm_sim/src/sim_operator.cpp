#include "gpipm_sim/sim_operator.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace gpipm::sim {

const char* to_string(Action::Type type) {
  switch (type) {
    case Action::Type::noop: return "noop";
    case Action::Type::remove: return "remove";
    case Action::Type::move: return "move";
  }
  return "?";
}

SimOperator::SimOperator(uint64_t seed, OperatorOptions options) : options_(options), random_(seed) {}

ActionResult SimOperator::apply(World& world, const Action& action) {
  ActionResult result;
  result.action = action;
  result.step = ++steps_;
  const WorldObject* object = action.type == Action::Type::noop ? nullptr : world.find(action.object_id);
  if (action.type != Action::Type::noop && !object) {
    std::ostringstream s;
    s << to_string(action.type) << ": no object with id " << action.object_id << " on the table";
    for (const auto& r : world.removed) {
      if (r.object.id == action.object_id) s << " (it is in bin '" << r.bin << "')";
    }
    result.reason = s.str();
  } else if (action.type == Action::Type::noop) {
    result.accepted = true;
  } else if (action.type == Action::Type::remove) {
    if (action.bin.empty()) {
      result.reason = "remove: object " + std::to_string(action.object_id) + ": no bin name given";
    } else {
      for (auto it = world.objects.begin(); it != world.objects.end(); ++it) {
        if (it->id == action.object_id) {
          world.removed.push_back({*it, action.bin});
          world.objects.erase(it);
          break;
        }
      }
      result.accepted = true;
    }
  } else {
    result = move(world, action);
    result.step = steps_;
  }
  log_.push_back(result);
  while (log_.size() > options_.log_capacity) log_.pop_front();
  return result;
}

// Further from the others; or, with isolate_near, among spots clear enough, nearer that point.
bool SimOperator::better_spot(const Eigen::Vector2d& xy, double gap, const Eigen::Vector2d& best,
                              double best_gap) const {
  if (!options_.isolate_near) return gap > best_gap;
  const bool clear = gap >= options_.isolation_clearance, best_clear = best_gap >= options_.isolation_clearance;
  if (clear != best_clear) return clear;
  if (!clear) return gap > best_gap;
  return (xy - *options_.isolate_near).norm() < (best - *options_.isolate_near).norm();
}

ActionResult SimOperator::move(World& world, const Action& action) {
  ActionResult result;
  result.action = action;
  WorldObject& object = *world.find(action.object_id);
  if (!object.hull) {
    result.reason = "move: object " + std::to_string(action.object_id) + " is not prepared (no mesh)";
    return result;
  }
  std::vector<Polygon2> others;
  for (const auto& o : world.objects) {
    if (o.id != object.id && o.hull) others.push_back(object_footprint(o));
  }
  const Eigen::Vector2d half = 0.5 * world.table.size;
  // The object keeps its height and its resting face: a horizontal translation and a turn about the vertical
  // through its origin keep it resting.
  Eigen::Isometry3d turned = object.pose;
  if (options_.turn_on_isolate)
    turned.linear() = Eigen::AngleAxisd(random_.uniform(0.5 * M_PI, 1.5 * M_PI), Eigen::Vector3d::UnitZ()) *
                      object.pose.linear();
  WorldObject candidate = object;
  candidate.pose = turned;
  const Polygon2 here = object_footprint(candidate);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& p : here) {
    lo = lo.cwiseMax(-half - p + object.pose.translation().head<2>());
    hi = hi.cwiseMin(half - p + object.pose.translation().head<2>());
  }
  lo += Eigen::Vector2d::Constant(options_.edge_margin);
  hi -= Eigen::Vector2d::Constant(options_.edge_margin);
  double best_gap = -std::numeric_limits<double>::infinity();
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  int in_view = 0;
  if (lo.x() <= hi.x() && lo.y() <= hi.y()) {
    for (int k = 0; k < options_.candidates; ++k) {
      const Eigen::Vector2d xy(random_.uniform(lo.x(), hi.x()), random_.uniform(lo.y(), hi.y()));
      if (options_.view) {
        candidate.pose.translation().head<2>() = xy;
        if (!options_.view->sees(candidate)) continue;
        ++in_view;
      }
      Polygon2 moved = here;
      for (auto& p : moved) p += xy - object.pose.translation().head<2>();
      double gap = std::numeric_limits<double>::infinity();
      for (const auto& o : others) gap = std::min(gap, polygon_gap(o, moved));
      if (better_spot(xy, gap, best, best_gap)) {
        best_gap = gap;
        best = xy;
      }
    }
  }
  if (options_.view && in_view == 0) {
    std::ostringstream s;
    s << "move: no spot for object " << object.id << " (" << object.model.category << ") where the camera sees it: "
      << "none of " << options_.candidates << " spots on the table is in view";
    result.reason = s.str();
    return result;
  }
  if (best_gap < options_.isolation_clearance) {
    std::ostringstream s;
    s << "move: no free spot for object " << object.id << " (" << object.model.category << "): the best of "
      << (options_.view ? in_view : options_.candidates) << " spots" << (options_.view ? " in the camera's view" : "")
      << " is " << best_gap << " m from its nearest neighbour, " << options_.isolation_clearance << " m needed";
    result.reason = s.str();
    return result;
  }
  object.pose = turned;
  object.pose.translation().head<2>() = best;
  result.accepted = true;
  result.new_pose = object.pose;
  return result;
}

int object_near(const World& world, const Eigen::Vector2d& xy, double radius, std::string* why) {
  // Distance from the point to each object's footprint (the xy box of its hull in the world frame; 0 inside):
  // a grasp aims at what the camera saw of the object, not at its model origin.
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& o : world.objects) {
    double d = (o.pose.translation().head<2>() - xy).norm();
    if (o.hull && !o.hull->vertices.empty()) {
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (const auto& v : o.hull->vertices) {
        const Eigen::Vector2d p = (o.pose * v.cast<double>()).head<2>();
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      d = (xy.cwiseMax(lo).cwiseMin(hi) - xy).norm();
    }
    if (d < best_d) best_d = d, best = o.id;
  }
  if (best != 0 && best_d <= radius) return best;
  if (why) {
    std::ostringstream s;
    s << "no object within " << radius << " m of (" << xy.x() << ", " << xy.y() << ")";
    if (best != 0) s << "; the nearest is " << best_d << " m away";
    *why = s.str();
  }
  return 0;
}

}  // namespace gpipm::sim
