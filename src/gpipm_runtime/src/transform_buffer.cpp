#include "gpipm/transform_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <sstream>
#include <utility>

namespace gpipm {

namespace {

using Reason = TransformError::Reason;

// A linear part further than this from a rotation is a caller bug, not rounding.
constexpr double kRotationTolerance = 1e-6;

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string describe_lookup(std::string_view target, std::string_view source, Time time) {
  return "cannot transform from " + quoted(source) + " to " + quoted(target) + " at " + time.to_string();
}

std::string join(const std::set<std::string, std::less<>>& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += quoted(n);
  }
  return out;
}

// Double-quoted YAML scalar; frame names are arbitrary strings.
std::string yaml_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

Eigen::Isometry3d make_isometry(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation.toRotationMatrix();
  t.translation() = translation;
  return t;
}

}  // namespace

TransformBuffer::TransformBuffer(Duration cache_time) : cache_time_(cache_time) {
  if (cache_time.nanoseconds < 0) {
    throw std::invalid_argument("TransformBuffer: cache_time must not be negative, got " + cache_time.to_string());
  }
}

void TransformBuffer::set_transform(const StampedTransform& t, std::string_view authority, bool is_static) {
  const auto fail = [&](const std::string& why) {
    throw TransformError(Reason::InvalidTransform, "rejected " + std::string(is_static ? "static" : "dynamic") +
                                                       " transform " + quoted(t.parent) + " -> " + quoted(t.child) +
                                                       " at " + t.stamp.to_string() + " from authority " +
                                                       quoted(authority) + ": " + why);
  };
  if (t.parent.empty()) fail("empty parent frame name");
  if (t.child.empty()) fail("empty child frame name");
  if (t.parent == t.child) fail("parent and child are the same frame");
  const Eigen::Matrix4d& m = t.transform.matrix();
  if (!m.allFinite()) fail("non-finite value in the transform");
  const Eigen::Matrix3d r = t.transform.linear();
  const double orthogonality_error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality_error > kRotationTolerance || r.determinant() < 0) {
    fail("the linear part is not a rotation (|R^T R - I| = " + std::to_string(orthogonality_error) +
         ", det = " + std::to_string(r.determinant()) + ")");
  }
  if (m.row(3).cwiseAbs().sum() - 1.0 > kRotationTolerance || std::abs(m(3, 3) - 1.0) > kRotationTolerance) {
    fail("the bottom row is not (0 0 0 1)");
  }

  Sample sample{t.stamp, t.parent, t.transform.translation(), Eigen::Quaterniond(r).normalized()};

  std::unique_lock lock(mutex_);
  auto [it, inserted] = links_.try_emplace(t.child);
  Link& link = it->second;
  if (!inserted && link.is_static != is_static) {
    fail("frame " + quoted(t.child) + " already has a " + (link.is_static ? "static" : "dynamic") +
         " transform from authority " + quoted(link.authority) + "; a frame is either static or dynamic");
  }
  link.is_static = is_static;
  if (is_static) {
    // A static transform replaces the previous one outright (this is also how a static frame is re-parented).
    link.samples.assign(1, std::move(sample));
  } else {
    if (!link.samples.empty()) {
      const Time newest = link.samples.back().stamp;
      if (newest - t.stamp > cache_time_) {
        fail("older than the cache window: newest sample is at " + newest.to_string() + ", cache time " +
             cache_time_.to_string());
      }
    }
    auto pos = std::lower_bound(link.samples.begin(), link.samples.end(), t.stamp,
                                [](const Sample& s, Time stamp) { return s.stamp < stamp; });
    if (pos != link.samples.end() && pos->stamp == t.stamp) {
      *pos = std::move(sample);  // republished stamp: the newer data wins
    } else {
      link.samples.insert(pos, std::move(sample));
    }
    // Prune relative to this link's newest stamp, so a slow link keeps its history while others move on.
    const Time cutoff = link.samples.back().stamp - cache_time_;
    while (link.samples.front().stamp < cutoff) link.samples.pop_front();
  }
  link.authority = std::string(authority);
  known_frames_.insert(t.parent);
  known_frames_.insert(t.child);
}

TransformBuffer::Step TransformBuffer::step_at(const std::string& child, const Link& link, Time time,
                                               std::string_view target, std::string_view source) const {
  const auto& samples = link.samples;
  if (link.is_static) {
    const Sample& only = samples.front();
    return Step{only.parent, make_isometry(only.translation, only.rotation)};
  }

  const Sample& oldest = samples.front();
  const Sample& newest = samples.back();
  if (time < oldest.stamp || time > newest.stamp) {
    const bool future = time > newest.stamp;
    throw TransformError(future ? Reason::ExtrapolationFuture : Reason::ExtrapolationPast,
                         describe_lookup(target, source, time) + ": lookup would require extrapolation into the " +
                             (future ? "future" : "past") + " on link " + quoted(newest.parent) + " -> " +
                             quoted(child) + " (authority " + quoted(link.authority) + "), which has data from " +
                             oldest.stamp.to_string() + " to " + newest.stamp.to_string());
  }
  auto next = std::lower_bound(samples.begin(), samples.end(), time,
                               [](const Sample& s, Time stamp) { return s.stamp < stamp; });
  if (next->stamp == time) return Step{next->parent, make_isometry(next->translation, next->rotation)};
  const Sample& before = *std::prev(next);
  const Sample& after = *next;
  if (before.parent != after.parent) {
    // A re-parenting takes effect at the stamp of the first sample with the new parent.
    return Step{before.parent, make_isometry(before.translation, before.rotation)};
  }
  const double ratio = static_cast<double>((time - before.stamp).nanoseconds) /
                       static_cast<double>((after.stamp - before.stamp).nanoseconds);
  const Eigen::Vector3d translation = before.translation + ratio * (after.translation - before.translation);
  const Eigen::Quaterniond rotation = before.rotation.slerp(ratio, after.rotation);
  return Step{before.parent, make_isometry(translation, rotation)};
}

void TransformBuffer::require_known(std::string_view frame, std::string_view target, std::string_view source) const {
  if (known_frames_.count(frame) != 0) return;
  throw TransformError(Reason::UnknownFrame,
                       "unknown frame " + quoted(frame) + " (looking up " + quoted(source) + " -> " + quoted(target) +
                           "); known frames: " + (known_frames_.empty() ? "none" : join(known_frames_)));
}

Time TransformBuffer::latest_common_time(std::string_view target, std::string_view source, bool* all_static) const {
  // Walk both frames up along each link's newest parent, recording the newest stamp of every dynamic link;
  // the common time is the oldest of those newest stamps on the path up to the common ancestor.
  struct Visit {
    std::optional<Time> oldest_newest;  // over the dynamic links from the start frame to here
  };
  std::map<std::string, Visit, std::less<>> source_path;
  std::string frame(source);
  std::optional<Time> bound;
  source_path[frame] = Visit{bound};
  for (;;) {
    auto it = links_.find(frame);
    if (it == links_.end()) break;
    const Sample& newest = it->second.samples.back();
    if (!it->second.is_static) bound = bound ? std::min(*bound, newest.stamp) : newest.stamp;
    frame = newest.parent;
    if (source_path.count(frame) != 0) {
      throw TransformError(Reason::Loop, "cannot transform from " + quoted(source) + " to " + quoted(target) +
                                             ": the parent links starting at " + quoted(source) +
                                             " form a loop through " + quoted(frame));
    }
    source_path[frame] = Visit{bound};
  }
  const std::string source_root = frame;

  frame = std::string(target);
  bound.reset();
  std::set<std::string, std::less<>> visited{frame};
  for (;;) {
    if (auto hit = source_path.find(frame); hit != source_path.end()) {
      const auto& other = hit->second.oldest_newest;
      std::optional<Time> common = bound;
      if (other) common = common ? std::min(*common, *other) : *other;
      *all_static = !common.has_value();
      return common.value_or(Time{});
    }
    auto it = links_.find(frame);
    if (it == links_.end()) break;
    const Sample& newest = it->second.samples.back();
    if (!it->second.is_static) bound = bound ? std::min(*bound, newest.stamp) : newest.stamp;
    frame = newest.parent;
    if (!visited.insert(frame).second) {
      throw TransformError(Reason::Loop, "cannot transform from " + quoted(source) + " to " + quoted(target) +
                                             ": the parent links starting at " + quoted(target) +
                                             " form a loop through " + quoted(frame));
    }
  }
  throw TransformError(Reason::NoPath, "cannot transform from " + quoted(source) + " to " + quoted(target) +
                                           " at the latest common time: no path between them; " + quoted(source) +
                                           " is in the tree rooted at " + quoted(source_root) + ", " +
                                           quoted(target) + " in the tree rooted at " + quoted(frame));
}

StampedTransform TransformBuffer::lookup_locked(std::string_view target, std::string_view source, Time time) const {
  require_known(target, target, source);
  require_known(source, target, source);
  StampedTransform result{std::string(target), std::string(source), time, Eigen::Isometry3d::Identity()};
  if (target == source) return result;

  if (time.is_zero()) {
    bool all_static = false;
    result.stamp = latest_common_time(target, source, &all_static);
  }
  const Time at = result.stamp;

  // Source side: frame -> frame_T_source for every frame on the way up. An error up here only matters if
  // the target side does not meet this path below the failing link, so it is kept, not thrown.
  std::map<std::string, Eigen::Isometry3d, std::less<>> source_path;
  std::optional<TransformError> source_error;
  std::string frame(source);
  Eigen::Isometry3d frame_T_source = Eigen::Isometry3d::Identity();
  source_path.emplace(frame, frame_T_source);
  for (;;) {
    auto it = links_.find(frame);
    if (it == links_.end()) break;
    try {
      Step step = step_at(frame, it->second, at, target, source);
      frame_T_source = step.transform * frame_T_source;
      frame = std::move(step.parent);
    } catch (const TransformError& e) {
      source_error = e;
      break;
    }
    if (!source_path.emplace(frame, frame_T_source).second) {
      throw TransformError(Reason::Loop, describe_lookup(target, source, at) + ": the parent links starting at " +
                                             quoted(source) + " form a loop through " + quoted(frame));
    }
    if (frame == target) {
      result.transform = frame_T_source;
      return result;
    }
  }
  const std::string source_root = frame;

  // Target side: climb until we meet the source path; then target_T_source = (common_T_target)^-1 common_T_source.
  frame = std::string(target);
  Eigen::Isometry3d frame_T_target = Eigen::Isometry3d::Identity();
  std::set<std::string, std::less<>> visited{frame};
  for (;;) {
    if (auto hit = source_path.find(frame); hit != source_path.end()) {
      result.transform = frame_T_target.inverse(Eigen::Isometry) * hit->second;
      return result;
    }
    auto it = links_.find(frame);
    if (it == links_.end()) break;
    Step step = step_at(frame, it->second, at, target, source);
    frame_T_target = step.transform * frame_T_target;
    frame = std::move(step.parent);
    if (!visited.insert(frame).second) {
      throw TransformError(Reason::Loop, describe_lookup(target, source, at) + ": the parent links starting at " +
                                             quoted(target) + " form a loop through " + quoted(frame));
    }
  }
  if (source_error) throw *source_error;
  throw TransformError(Reason::NoPath, describe_lookup(target, source, at) + ": no path between them; " +
                                           quoted(source) + " is in the tree rooted at " + quoted(source_root) +
                                           ", " + quoted(target) + " in the tree rooted at " + quoted(frame));
}

StampedTransform TransformBuffer::lookup(std::string_view target, std::string_view source, Time time) const {
  std::shared_lock lock(mutex_);
  return lookup_locked(target, source, time);
}

bool TransformBuffer::can_transform(std::string_view target, std::string_view source, Time time,
                                    std::string* why) const {
  std::shared_lock lock(mutex_);
  try {
    lookup_locked(target, source, time);
    if (why) why->clear();
    return true;
  } catch (const TransformError& e) {
    if (why) *why = e.what();
    return false;
  }
}

std::vector<std::string> TransformBuffer::frames() const {
  std::shared_lock lock(mutex_);
  return {known_frames_.begin(), known_frames_.end()};
}

std::string TransformBuffer::to_yaml() const {
  std::shared_lock lock(mutex_);
  std::ostringstream out;
  out << "cache_time: " << time_detail::format_nanos(cache_time_.nanoseconds) << "\n";
  if (known_frames_.empty()) {
    out << "frames: []\n";
    return out.str();
  }
  out << "frames:\n";
  for (const auto& name : known_frames_) {
    out << "  - name: " << yaml_string(name) << "\n";
    auto it = links_.find(name);
    if (it == links_.end()) {
      out << "    parent: null\n";  // a root: only ever seen as a parent
      continue;
    }
    const Link& link = it->second;
    out << "    parent: " << yaml_string(link.samples.back().parent) << "\n"
        << "    authority: " << yaml_string(link.authority) << "\n"
        << "    static: " << (link.is_static ? "true" : "false") << "\n"
        << "    samples: " << link.samples.size() << "\n"
        << "    oldest_stamp: " << link.samples.front().stamp.to_string() << "\n"
        << "    latest_stamp: " << link.samples.back().stamp.to_string() << "\n";
  }
  return out.str();
}

void TransformBuffer::clear() {
  std::unique_lock lock(mutex_);
  links_.clear();
  known_frames_.clear();
}

}  // namespace gpipm
