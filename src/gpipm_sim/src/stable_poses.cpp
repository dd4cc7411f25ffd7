#include "gpipm_sim/stable_poses.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gpipm_sim/convex_hull.hpp"

namespace gpipm::sim {

namespace {

// Solid angle of triangle (a, b, c) seen from the origin (Van Oosterom and Strackee).
double solid_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = std::abs(a.dot(b.cross(c)));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

// Signed distance from p to the boundary of a counter-clockwise convex polygon: positive inside.
double inside_margin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const Eigen::Vector2d edge = b - a;
    const double len = edge.norm();
    if (len <= 0) continue;
    // Left of a counter-clockwise edge is inside.
    const double d = (edge.x() * (p.y() - a.y()) - edge.y() * (p.x() - a.x())) / len;
    margin = std::min(margin, d);
  }
  return margin;
}

// The smallest rotation taking unit vector a onto unit vector b; the angle from atan2 stays accurate when the
// two are nearly opposite (a face pointing straight up), where the half-angle formula loses digits.
Eigen::Matrix3d rotation_onto(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d axis = a.cross(b);
  const double s = axis.norm(), c = a.dot(b);
  if (s < 1e-15) {
    if (c > 0) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(M_PI, a.unitOrthogonal()).toRotationMatrix();
  }
  return Eigen::AngleAxisd(std::atan2(s, c), axis / s).toRotationMatrix();
}

// The plane of every hull triangle: unit normal (zero for a degenerate one), offset along it, area.
struct HullPlanes {
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets, areas;
};

HullPlanes hull_planes(const TriangleMesh& hull) {
  const std::size_t n = hull.faces.size();
  HullPlanes planes{std::vector<Eigen::Vector3d>(n), std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t f = 0; f < n; ++f) {
    const Eigen::Vector3d a = hull.vertices[hull.faces[f][0]].cast<double>();
    const Eigen::Vector3d b = hull.vertices[hull.faces[f][1]].cast<double>();
    const Eigen::Vector3d c = hull.vertices[hull.faces[f][2]].cast<double>();
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    planes.areas[f] = 0.5 * cross.norm();
    planes.normals[f] = planes.areas[f] > 0 ? Eigen::Vector3d(cross.normalized()) : Eigen::Vector3d::Zero();
    planes.offsets[f] = planes.normals[f].dot(a);
  }
  return planes;
}

// Coplanar hull triangles grouped into support faces, largest triangles first so that each group's normal is that
// of its best-conditioned triangle (its first member).
std::vector<std::vector<std::size_t>> support_faces(const TriangleMesh& hull, const HullPlanes& planes,
                                                    const StablePoseOptions& options) {
  const std::size_t n = planes.areas.size();
  const auto& areas = planes.areas;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return areas[a] > areas[b]; });
  const Bounds box = bounds(hull);
  const double distance_tolerance = 1e-5 * std::max(box.size().norm(), 1e-9);
  const double cos_tolerance = std::cos(options.coplanar_angle);
  std::vector<int> group(n, -1);
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i : order) {
    if (group[i] >= 0 || areas[i] <= 0) continue;
    const int g = static_cast<int>(groups.size());
    groups.push_back({});
    for (std::size_t j : order) {
      if (group[j] >= 0 || areas[j] <= 0) continue;
      if (planes.normals[j].dot(planes.normals[i]) >= cos_tolerance &&
          std::abs(planes.offsets[j] - planes.offsets[i]) <= distance_tolerance) {
        group[j] = g;
        groups.back().push_back(j);
      }
    }
  }
  return groups;
}

// The pose resting on one support face; its probability is (for now) the face's solid angle from the centre of
// mass. False when the face spans no area.
bool pose_on(const TriangleMesh& hull, const Eigen::Vector3d& com, const HullPlanes& planes,
             const std::vector<std::size_t>& members, StablePose& pose) {
  const Eigen::Vector3d normal = planes.normals[members.front()];
  // 2D coordinates in the support plane.
  const Eigen::Vector3d u = normal.unitOrthogonal();
  const Eigen::Vector3d v = normal.cross(u);
  std::vector<Eigen::Vector2d> points;
  double omega = 0;
  for (std::size_t f : members) {
    for (uint32_t k : hull.faces[f]) {
      const Eigen::Vector3d p = hull.vertices[k].cast<double>();
      points.emplace_back(u.dot(p), v.dot(p));
    }
    omega += solid_angle(hull.vertices[hull.faces[f][0]].cast<double>() - com,
                         hull.vertices[hull.faces[f][1]].cast<double>() - com,
                         hull.vertices[hull.faces[f][2]].cast<double>() - com);
  }
  const std::vector<Eigen::Vector2d> polygon = convex_hull_2d(points);
  if (polygon.size() < 3) return false;
  pose.support_normal = normal;
  pose.rotation = rotation_onto(normal, -Eigen::Vector3d::UnitZ());
  pose.margin = inside_margin(polygon, {u.dot(com), v.dot(com)});
  pose.probability = omega;
  pose.com_height = planes.offsets[members.front()] - normal.dot(com);
  return true;
}

// Probabilities that sum to one, likeliest first; rare poses go, but never all of them: the most likely one stays.
void normalise(std::vector<StablePose>& poses, double total, const StablePoseOptions& options) {
  for (auto& p : poses) p.probability /= total;
  std::stable_sort(poses.begin(), poses.end(),
                   [](const StablePose& a, const StablePose& b) { return a.probability > b.probability; });
  poses.erase(std::remove_if(poses.begin() + 1, poses.end(),
                             [&](const StablePose& p) { return p.probability < options.min_probability; }),
              poses.end());
  // Renormalise after dropping the rare ones.
  double kept = 0;
  for (const auto& p : poses) kept += p.probability;
  for (auto& p : poses) p.probability /= kept;
}

}  // namespace

std::vector<StablePose> stable_poses(const TriangleMesh& mesh, const StablePoseOptions& options) {
  const TriangleMesh hull = convex_hull(mesh);
  const Eigen::Vector3d com = centre_of_mass(mesh);
  const HullPlanes planes = hull_planes(hull);
  std::vector<StablePose> poses;
  // Nearly round objects (balls, fruit) may have no face with the wanted margin: they still rest on the face over
  // which their centre of mass lies best.
  StablePose best_unstable;
  best_unstable.margin = -1;
  double total = 0;
  for (const auto& members : support_faces(hull, planes, options)) {
    StablePose pose;
    if (!pose_on(hull, com, planes, members, pose)) continue;
    if (pose.margin < options.min_margin) {
      if (pose.margin > 0 && pose.margin > best_unstable.margin) best_unstable = pose;
      continue;
    }
    poses.push_back(pose);
    total += pose.probability;
  }
  if (poses.empty() && best_unstable.margin > 0) {
    poses.push_back(best_unstable);
    total = best_unstable.probability;
  }
  if (!poses.empty()) normalise(poses, total, options);
  return poses;
}

Eigen::Isometry3d resting_pose(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation, double yaw,
                               const Eigen::Vector2d& xy, double table_height) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * rotation;
  const Eigen::Vector3d com = r * centre_of_mass(mesh);
  double min_z = std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices) min_z = std::min(min_z, (r * v.cast<double>()).z());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = Eigen::Vector3d(xy.x() - com.x(), xy.y() - com.y(), table_height - min_z);
  return pose;
}

}  // namespace gpipm::sim
