#pragma once
// Which action a perception-action cycle ends with (thesis chapter 5): sort the object the classifier is surest
// of into its category's bin, or isolate one it is unsure of and look again. A policy sees only what the scene
// model holds about each object (its fused class belief), never the ground truth.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gpipm_sorting/category_sizes.hpp"

namespace gpipm::sorting {

// One object on the table as the scene model tracks it.
struct TrackView {
  std::uint32_t track_id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world frame
  Eigen::VectorXd belief;                              // fused class probabilities, parallel to the class names
  int investigations = 0;                              // times it was isolated and looked at again
  int looks = 0;                                       // times it was looked at again from another viewpoint
  int views = 0;                                       // views of it the belief fuses
  // What says the segment may not be one whole object, beyond the class belief (segment_doubt.hpp):
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();   // its box's edges, largest first (metres); zero: unknown
  double novelty = 0.0;   // the GP's latent variance relative to the prior's, 0 (like training) .. 1 (unlike any)
  int merges = 0;         // views in which its segment also held another track's voxels
  int splits = 0;         // views in which its voxels came as two or more segments
  int label() const;                                   // argmax of belief
  double confidence() const;                           // max of belief
};

struct Decision {
  enum class Kind { sort, isolate, look, none };  // look: observe it again from another viewpoint
  Kind kind = Kind::none;
  std::uint32_t track_id = 0;
  int bin = -1;            // class index of the destination bin (sort); PolicyOptions::unknown_bin sets it aside
  std::string reason;      // why, for the cycle report
  // isolate: the track's segment likely held more than this object, so the views so far are not its own evidence
  // (the scene model restarts its belief at the new place).
  bool restart_belief = false;
};

struct PolicyOptions {
  // gp_ipm / svm: sort only when the chance that the object lands in its right bin is above this (the belief's
  // confidence, discounted by the doubt that the segment is one whole object).
  double confidence_threshold = 0.8;
  int max_investigations = 2;         // an object is isolated at most this often, then sorted anyway
  int max_looks = 1;                  // and looked at again from another viewpoint at most this often
  // What an investigation costs against a sort (1): isolating moves an object, looking only moves the camera.
  double isolate_cost = 1.0;
  double look_cost = 0.5;
  // Investigate only when the expected gain in right-bin chance per unit cost reaches this; else sort the best.
  double min_gain_per_cost = 0.05;
  // Size judgement (category_sizes.hpp): a segment edge this many times the category's largest is likely two
  // objects; a largest edge below this share of the category's smallest is likely part of one. Null sizes: off.
  double oversize_limit = 1.2;
  double undersize_limit = 0.6;
  std::shared_ptr<const CategorySizes> sizes;
  std::vector<std::string> class_names;  // parallel to the beliefs: what the size table is looked up by
  // Off: the interactive policy judges a track by its belief alone (no size, overlap or split doubts), as before
  // issue 22; for ablations.
  bool segment_doubts = true;
  std::uint64_t seed = 1;             // random
  // Open set: the class index of the "unknown" bin, where an object unlike every known class is set aside (the
  // classifier appends it after the known classes; it is fused over views like any class). -1: closed set.
  int unknown_bin = -1;
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  // `tracks` are the objects still on the table (none: Kind::none); `classes` the number of bins.
  virtual Decision choose(const std::vector<TrackView>& tracks, int classes) = 0;
};

// "gp_ipm" and "svm" (the interactive policy, interactive_policy.hpp; which classifier feeds it is the caller's
// choice), "greedy"
// (always sort the most confident, never investigate), "random" (a random object into a random bin, the
// thesis's baseline). Throws std::invalid_argument listing the names for anything else.
// A sort of `t` into the bin of its most likely class; when that is the open set's "unknown" (`unknown_bin`), the
// object is set aside and the reason says so.
Decision sort_decision(const TrackView& t, const std::string& why, int unknown_bin);

std::unique_ptr<Policy> make_policy(const std::string& name, const PolicyOptions& options = {});
const std::vector<std::string>& policy_names();

}  // namespace gpipm::sorting
