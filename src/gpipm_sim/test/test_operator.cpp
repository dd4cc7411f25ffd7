// The simulated operator: remove into bins, move to a free spot, refuse what cannot be done.
#include <gtest/gtest.h>

#include <cmath>

#include "gpipm_sim/sim_operator.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "gpipm_sim/world_yaml.hpp"

using namespace gpipm::sim;

namespace {

double nearest_gap(const World& world, int id) {
  const Polygon2 mine = object_footprint(*world.find(id));
  double gap = 1e9;
  for (const auto& o : world.objects) {
    if (o.id != id) gap = std::min(gap, polygon_gap(object_footprint(o), mine));
  }
  return gap;
}

}  // namespace

TEST(SimOperator, RemoveSortsIntoABin) {
  World world = generate_world(21, 6);
  SimOperator op(1);
  const ActionResult r = op.apply(world, Action::remove(3, "cans"));
  EXPECT_TRUE(r.accepted) << r.reason;
  EXPECT_EQ(r.step, 1u);
  EXPECT_EQ(world.objects.size(), 5u);
  EXPECT_EQ(world.find(3), nullptr);
  ASSERT_EQ(world.removed.size(), 1u);
  EXPECT_EQ(world.removed[0].bin, "cans");
  EXPECT_EQ(world.removed[0].object.id, 3);
  EXPECT_TRUE(check_world(world).empty());
  // Removing it again is refused and says where it went; the bin survives a YAML round trip.
  const ActionResult again = op.apply(world, Action::remove(3, "cans"));
  EXPECT_FALSE(again.accepted);
  EXPECT_NE(again.reason.find("bin 'cans'"), std::string::npos) << again.reason;
  const World back = parse_world(world_to_yaml(world));
  ASSERT_EQ(back.removed.size(), 1u);
  EXPECT_EQ(back.removed[0].bin, "cans");
  EXPECT_EQ(back.next_id(), 7);
}

TEST(SimOperator, MoveIsolatesTheObject) {
  World world = generate_world(22, 8);
  SimOperator op(2);
  // The object with the nearest neighbour.
  int target = world.objects.front().id;
  for (const auto& o : world.objects) {
    if (nearest_gap(world, o.id) < nearest_gap(world, target)) target = o.id;
  }
  const Eigen::Isometry3d before = world.find(target)->pose;
  const ActionResult r = op.apply(world, Action::move(target));
  ASSERT_TRUE(r.accepted) << r.reason;
  ASSERT_TRUE(r.new_pose.has_value());
  EXPECT_FALSE(r.new_pose->translation().isApprox(before.translation()));
  // Turned about the vertical by 90 to 270 degrees (another side faces the camera), still on the same face.
  const Eigen::AngleAxisd turn(r.new_pose->linear() * before.linear().transpose());
  EXPECT_NEAR(std::abs(turn.axis().z()), 1.0, 1e-9);
  EXPECT_GE(turn.angle(), 0.5 * M_PI - 1e-9);
  EXPECT_NEAR(r.new_pose->translation().z(), before.translation().z(), 1e-12);
  EXPECT_GE(nearest_gap(world, target), OperatorOptions{}.isolation_clearance);
  const auto problems = check_world(world);
  EXPECT_TRUE(problems.empty()) << problems.front();

  // Without the turn, the orientation is kept.
  OperatorOptions keep;
  keep.turn_on_isolate = false;
  SimOperator still(5, keep);
  const Eigen::Isometry3d now = world.find(target)->pose;
  const ActionResult k = still.apply(world, Action::move(target));
  ASSERT_TRUE(k.accepted) << k.reason;
  EXPECT_TRUE(k.new_pose->linear().isApprox(now.linear()));
}

TEST(SimOperator, InvalidActionsAreRefusedAndChangeNothing) {
  World world = generate_world(23, 5);
  const std::string before = world_to_yaml(world);
  SimOperator op(3);
  ActionResult r = op.apply(world, Action::remove(99, "bin"));
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("no object with id 99"), std::string::npos) << r.reason;
  r = op.apply(world, Action::move(-4));
  EXPECT_FALSE(r.accepted);
  r = op.apply(world, Action::remove(1, ""));
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("bin"), std::string::npos);
  r = op.apply(world, Action::noop());
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(world_to_yaml(world), before);
  ASSERT_EQ(op.log().size(), 4u);
  EXPECT_EQ(op.log().back().step, 4u);
}

TEST(SimOperator, LogKeepsTheLatestResultsAndStepsCountEveryAction) {
  World world = generate_world(23, 5);
  OperatorOptions options;
  options.log_capacity = 3;
  SimOperator op(3, options);
  for (int i = 0; i < 5; ++i) op.apply(world, Action::noop());
  EXPECT_EQ(op.steps(), 5u);
  ASSERT_EQ(op.log().size(), 3u);
  EXPECT_EQ(op.log().front().step, 3u);
  EXPECT_EQ(op.log().back().step, 5u);
}

TEST(SimOperator, NoFreeSpotOnACrowdedTable) {
  // Ten objects on a 1.2 x 0.8 m table and a wish for 80 cm of free space around the moved one.
  World world = generate_world(24, 10);
  const std::string before = world_to_yaml(world);
  OperatorOptions options;
  options.isolation_clearance = 0.8;
  SimOperator op(4, options);
  const ActionResult r = op.apply(world, Action::move(1));
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("no free spot"), std::string::npos) << r.reason;
  EXPECT_EQ(world_to_yaml(world), before);
}

TEST(SimOperator, IsolatesOnlyWhereTheCameraSeesTheObject) {
  OperatorOptions options;
  options.view = default_camera_view(Table{});
  SimOperator in_view(7, options), anywhere(7);
  int out_without = 0;
  for (uint64_t seed = 30; seed < 36; ++seed) {
    World a = generate_world(seed, 6), b = a;
    for (const auto& o : World(a).objects) {
      const ActionResult r = in_view.apply(a, Action::move(o.id));
      ASSERT_TRUE(r.accepted) << r.reason;
      EXPECT_TRUE(options.view->sees(*a.find(o.id))) << "seed " << seed << " object " << o.id;
      EXPECT_GE(nearest_gap(a, o.id), options.isolation_clearance);
      ASSERT_TRUE(anywhere.apply(b, Action::move(o.id)).accepted);
      out_without += !options.view->sees(*b.find(o.id));
    }
  }
  // Without the view, isolated objects often end up out of sight (about half of them at the default camera).
  EXPECT_GT(out_without, 3);

  // A camera that sees none of the table: refused, saying so, and nothing moves.
  OperatorOptions blind = options;
  blind.view->world_T_camera = look_at({0, 0, 2}, {0, 0, 3});
  SimOperator cannot(8, blind);
  World world = generate_world(30, 4);
  const Eigen::Isometry3d before = world.objects[0].pose;
  const ActionResult r = cannot.apply(world, Action::move(world.objects[0].id));
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("where the camera sees it"), std::string::npos) << r.reason;
  EXPECT_TRUE(world.objects[0].pose.isApprox(before));
}

TEST(SimOperator, IsolatesNearAPointWhenAsked) {
  OperatorOptions near_middle;
  near_middle.isolate_near = Eigen::Vector2d::Zero();
  double near_sum = 0, far_sum = 0;
  for (uint64_t seed = 40; seed < 46; ++seed) {
    World a = generate_world(seed, 6), b = a;
    prepare(a);
    prepare(b);
    SimOperator near_op(3, near_middle), far_op(3);
    const int id = a.objects.front().id;
    const ActionResult near = near_op.apply(a, Action::move(id)), far = far_op.apply(b, Action::move(id));
    ASSERT_TRUE(near.accepted && far.accepted) << near.reason << far.reason;
    EXPECT_GE(nearest_gap(a, id), near_middle.isolation_clearance);  // still set apart
    near_sum += near.new_pose->translation().head<2>().norm();
    far_sum += far.new_pose->translation().head<2>().norm();
  }
  EXPECT_LT(near_sum, 0.5 * far_sum);
}
