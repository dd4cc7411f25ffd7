#include "gpipm_scene/scene_parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gpipm::scene {

namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& rule) {
  std::ostringstream message;
  message << "SceneParameters." << field << " = " << value << ": " << rule;
  throw std::invalid_argument(message.str());
}

void positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0) bad(field, value, "must be a finite number > 0");
}

void share(const char* field, double value) {
  if (!std::isfinite(value) || value < 0 || value > 1) bad(field, value, "must be in [0, 1]");
}

void open_probability(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0 || value >= 1) bad(field, value, "must be in (0, 1)");
}

}  // namespace

void SceneParameters::validate() const {
  positive("resolution", resolution);
  for (int a = 0; a < 3; ++a) {
    const std::string axis_name(1, "xyz"[a]);
    if (!std::isfinite(workspace.min()[a]) || !std::isfinite(workspace.max()[a]))
      bad("workspace." + axis_name, workspace.min()[a], "the workspace box must be finite");
    if (workspace.max()[a] - workspace.min()[a] < resolution)
      bad("workspace.max." + axis_name, workspace.max()[a],
          "must exceed workspace.min." + axis_name + " (" + std::to_string(workspace.min()[a]) +
              ") by at least one voxel");
  }
  positive("max_range", max_range);
  open_probability("probability_hit", probability_hit);
  open_probability("probability_miss", probability_miss);
  if (probability_hit <= 0.5) bad("probability_hit", probability_hit, "must be > 0.5 (a hit is evidence of occupancy)");
  if (probability_miss >= 0.5) bad("probability_miss", probability_miss, "must be < 0.5 (a miss is evidence of free space)");
  open_probability("clamping_min", clamping_min);
  open_probability("clamping_max", clamping_max);
  if (clamping_min >= 0.5 || clamping_max <= 0.5)
    bad("clamping_min", clamping_min, "needs clamping_min < 0.5 < clamping_max (" + std::to_string(clamping_max) + ")");
  if (class_count < 0) bad("class_count", class_count, "must be >= 0 (0: taken from the first object)");
  open_probability("probability_floor", probability_floor);
  positive("probability_sum_tolerance", probability_sum_tolerance);
  positive("gate_distance", gate_distance);
  share("min_overlap", min_overlap);
  share("min_observed_fraction", min_observed_fraction);
  share("free_fraction", free_fraction);
  share("min_free_share", min_free_share);
  if (min_observed_fraction == 0) bad("min_observed_fraction", 0, "must be > 0 (an unseen place proves nothing)");
  if (free_fraction == 0) bad("free_fraction", 0, "must be > 0");
  positive("move_distance", move_distance);
  if (!(viewpoint_resolution >= 0) || !std::isfinite(viewpoint_resolution))
    bad("viewpoint_resolution", viewpoint_resolution, "must be >= 0 (0: every view is new evidence)");
  positive("refind_max_cost", refind_max_cost);
  positive("refind_max_cost_after_move", refind_max_cost_after_move);
  share("appear_free_share", appear_free_share);
  if (appear_free_share == 0) bad("appear_free_share", 0, "must be > 0 (0 would call every new object appeared)");
  if (appear_min_voxels < 1) bad("appear_min_voxels", appear_min_voxels, "must be >= 1");
}

}  // namespace gpipm::scene
