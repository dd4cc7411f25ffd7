#pragma once
// A transform tree in the manner of tf2's buffer: each child frame has one parent link, either static
// (valid at all times) or a time-stamped history that lookups interpolate. Lookups walk both frames up
// to their common ancestor. No DDS in here; the /tf and /tf_static adapters feed set_transform().
#include <Eigen/Geometry>

#include <deque>
#include <map>
#include <set>
#include <shared_mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gpipm/time.hpp"

namespace gpipm {

// `transform` maps points expressed in `child` into `parent` (parent_T_child).
struct StampedTransform {
  std::string parent;
  std::string child;
  Time stamp;
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
};

class TransformError : public std::runtime_error {
 public:
  enum class Reason {
    InvalidTransform,     // set_transform: bad frame names, non-finite or non-rigid transform, too old, ...
    UnknownFrame,         // lookup: a frame no transform mentions
    NoPath,               // lookup: frames are in different trees
    ExtrapolationPast,    // lookup: requested time is before the oldest sample of a link
    ExtrapolationFuture,  // lookup: requested time is after the newest sample of a link
    Loop,                 // lookup: the parent links form a cycle
  };
  TransformError(Reason reason, const std::string& what) : std::runtime_error(what), reason_(reason) {}
  Reason reason() const noexcept { return reason_; }

 private:
  Reason reason_;
};

class TransformBuffer {
 public:
  explicit TransformBuffer(Duration cache_time = seconds(10));

  // authority = who published it, for error messages and to_yaml(). Throws TransformError
  // (InvalidTransform) on empty or equal frame names, non-finite values, a linear part that is not a
  // rotation, a dynamic transform for a static frame or vice versa, or a stamp older than the cache window.
  // A transform with a new parent re-parents the child (for dynamic frames: from that stamp on).
  void set_transform(const StampedTransform& transform, std::string_view authority, bool is_static);

  // target_T_source at `time` (maps points in `source` to `target`); result.parent = target,
  // result.child = source, result.stamp = the time used. Time{} (0) = the latest time all links on the
  // path share (0 if they are all static). Throws TransformError.
  StampedTransform lookup(std::string_view target, std::string_view source, Time time) const;
  bool can_transform(std::string_view target, std::string_view source, Time time, std::string* why = nullptr) const;

  // Every frame that is a child or a parent of some transform, sorted.
  std::vector<std::string> frames() const;
  // frames, parents, authorities, static flag, oldest/latest stamps and sample counts, as YAML.
  std::string to_yaml() const;
  void clear();

  Duration cache_time() const { return cache_time_; }

 private:
  struct Sample {
    Time stamp;
    std::string parent;
    Eigen::Vector3d translation;
    Eigen::Quaterniond rotation;
  };
  // The link from one child frame to its parent(s) over time, sorted by stamp (static: exactly one sample).
  struct Link {
    bool is_static = false;
    std::string authority;  // of the most recent set_transform
    std::deque<Sample> samples;
  };
  // One step of a walk towards the root: the parent at the time asked for and parent_T_child.
  struct Step {
    std::string parent;
    Eigen::Isometry3d transform;
  };

  Step step_at(const std::string& child, const Link& link, Time time, std::string_view target,
               std::string_view source) const;
  Time latest_common_time(std::string_view target, std::string_view source, bool* all_static) const;
  StampedTransform lookup_locked(std::string_view target, std::string_view source, Time time) const;
  void require_known(std::string_view frame, std::string_view target, std::string_view source) const;

  Duration cache_time_;
  mutable std::shared_mutex mutex_;
  std::map<std::string, Link, std::less<>> links_;  // keyed by child frame
  std::set<std::string, std::less<>> known_frames_;
};

}  // namespace gpipm
