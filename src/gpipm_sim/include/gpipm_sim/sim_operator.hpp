#pragma once
// The simulated operator (or arm): takes an object off the table into a named bin, moves one to a free spot
// away from the others (isolates it), or does nothing. Invalid actions are refused with a reason and leave the
// world as it was; accepted ones leave it consistent (check_world finds nothing).
#include <Eigen/Geometry>

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/random.hpp"
#include "gpipm_sim/world.hpp"

namespace gpipm::sim {

struct Action {
  enum class Type { noop, remove, move };
  Type type = Type::noop;
  int object_id = 0;
  std::string bin;  // remove only

  static Action noop() { return {}; }
  static Action remove(int id, std::string bin) { return {Type::remove, id, std::move(bin)}; }
  static Action move(int id) { return {Type::move, id, {}}; }
};
const char* to_string(Action::Type type);

struct ActionResult {
  Action action;
  bool accepted = false;
  std::string reason;                        // why it was refused; empty when accepted
  std::optional<Eigen::Isometry3d> new_pose; // move: where the object went
  std::size_t step = 0;                      // 1 for the operator's first action
};

struct OperatorOptions {
  double isolation_clearance = 0.06;  // a moved object keeps at least this gap to every other (metres)
  double edge_margin = 0.03;          // and this far from the table edges
  int candidates = 600;               // random spots tried; the one furthest from the others wins
  // When set: of the spots that keep isolation_clearance, the one nearest this point (world xy) wins instead,
  // such as where the camera looks: an object set apart at the table's far corner is seen from further than
  // anything the classifier learnt from.
  std::optional<Eigen::Vector2d> isolate_near;
  // An isolated object is also turned about the vertical by 90 to 270 degrees, as a hand setting it apart would:
  // the camera then sees another side of it, which is what makes looking again informative.
  bool turn_on_isolate = true;
  // When set, an isolated object is only put where this camera sees its whole hull: set apart out of the robot's
  // sight, it could never be looked at again (nor sorted).
  std::optional<CameraView> view;
  // log() keeps the most recent results only: a soak of thousands of actions would otherwise grow by each one.
  std::size_t log_capacity = 1000;
};

class SimOperator {
 public:
  explicit SimOperator(uint64_t seed = 1, OperatorOptions options = {});

  // Objects of the world must be prepared. Never throws for a bad action: it is refused in the result.
  ActionResult apply(World& world, const Action& action);

  // The latest results (at most options.log_capacity), oldest first; steps count every action since construction.
  const std::deque<ActionResult>& log() const { return log_; }
  std::size_t steps() const { return steps_; }

 private:
  ActionResult move(World& world, const Action& action);
  bool better_spot(const Eigen::Vector2d& xy, double gap, const Eigen::Vector2d& best, double best_gap) const;
  OperatorOptions options_;
  Random random_;
  std::deque<ActionResult> log_;
  std::size_t steps_ = 0;
};

// What an arm told "the object at this point" grasps: the object on the table whose footprint (the xy box of its
// hull in the world frame) is nearest to `xy` (world frame, metres) and within `radius`, or 0 (and `why`, if
// given, says what was there instead). Objects need prepare() for their hull; without one, their position counts.
int object_near(const World& world, const Eigen::Vector2d& xy, double radius, std::string* why = nullptr);

}  // namespace gpipm::sim
