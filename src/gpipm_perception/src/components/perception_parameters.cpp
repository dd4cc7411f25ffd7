#include "gpipm_perception/perception_parameters.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace gpipm::perception {
namespace {

double number(gpipm::ParameterStore& s, const std::string& name, double value, const std::string& description) {
  return s.declare(name, gpipm::ParameterValue(value), description).get<double>();
}
int64_t integer(gpipm::ParameterStore& s, const std::string& name, int64_t value, const std::string& description) {
  return s.declare(name, gpipm::ParameterValue(value), description).get<int64_t>();
}
std::string text(gpipm::ParameterStore& s, const std::string& name, const std::string& value,
                 const std::string& description) {
  return s.declare(name, gpipm::ParameterValue(value), description).get<std::string>();
}
std::vector<double> numbers(gpipm::ParameterStore& s, const std::string& name, std::vector<double> value,
                            const std::string& description) {
  return s.declare(name, gpipm::ParameterValue(std::move(value)), description).get<std::vector<double>>();
}

Eigen::Vector3f vector3(const std::vector<double>& v, const std::string& name) {
  if (v.size() != 3)
    throw gpipm::ParameterError("parameter " + name + " needs three numbers [x, y, z], got " +
                                std::to_string(v.size()));
  return Eigen::Vector3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

std::size_t count(int64_t value, const std::string& name) {
  if (value < 0) throw std::invalid_argument("parameter " + name + " must not be negative, got " + std::to_string(value));
  return static_cast<std::size_t>(value);
}

}  // namespace

SegmentationParameters declare_segmentation_parameters(gpipm::ParameterStore& s) {
  SegmentationParameters p;
  auto from = [](const Eigen::Vector3f& v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
  p.workspace_min = vector3(numbers(s, "workspace.min", from(p.workspace_min),
                                    "lower corner of the workspace box [x, y, z], metres, in workspace.frame"),
                            "workspace.min");
  p.workspace_max = vector3(numbers(s, "workspace.max", from(p.workspace_max),
                                    "upper corner of the workspace box [x, y, z], metres, in workspace.frame"),
                            "workspace.max");
  p.voxel_size = static_cast<float>(number(s, "voxel_size", p.voxel_size, "voxel grid leaf, metres (0 = off)"));
  p.plane_distance =
      static_cast<float>(number(s, "plane.distance", p.plane_distance, "RANSAC inlier distance of the table, metres"));
  p.plane_max_iterations = static_cast<int>(
      integer(s, "plane.max_iterations", p.plane_max_iterations, "RANSAC iterations for the table plane"));
  const auto normal = numbers(s, "plane.normal", {},
                              "expected table normal [x, y, z] in workspace.frame; [] accepts any orientation");
  if (!normal.empty()) p.expected_plane_normal = vector3(normal, "plane.normal");
  p.max_plane_angle = static_cast<float>(
      number(s, "plane.max_angle_deg", p.max_plane_angle * 180.0 / M_PI,
             "largest angle between the table and plane.normal, degrees") * M_PI / 180.0);
  p.min_plane_fraction = static_cast<float>(number(s, "plane.min_fraction", p.min_plane_fraction,
                                                   "share of the workspace points the table must hold"));
  p.min_object_height = static_cast<float>(
      number(s, "object.min_height", p.min_object_height, "objects start this far above the table, metres"));
  p.max_object_height = static_cast<float>(
      number(s, "object.max_height", p.max_object_height, "and end this far above it, metres"));
  p.cluster_tolerance = static_cast<float>(
      number(s, "cluster.tolerance", p.cluster_tolerance, "Euclidean clustering distance, metres"));
  p.min_cluster_points = count(integer(s, "cluster.min_points", static_cast<int64_t>(p.min_cluster_points),
                                       "smallest object, in points of the input cloud"),
                               "cluster.min_points");
  p.max_cluster_points = count(integer(s, "cluster.max_points", static_cast<int64_t>(p.max_cluster_points),
                                       "largest object, in points of the input cloud"),
                               "cluster.max_points");
  p.surface_edges = s.declare("edges.enabled", gpipm::ParameterValue(p.surface_edges),
                              "organized clouds: segment in image space where the surface breaks (off: clusters)")
                        .get<bool>();
  auto& e = p.edges;
  e.smoothing_pixels = static_cast<int>(integer(s, "edges.smoothing_pixels", e.smoothing_pixels,
                                                "half-width of the box points are averaged over, pixels"));
  e.depth_jump = static_cast<float>(number(s, "edges.depth_jump", e.depth_jump,
                                           "neighbours further apart than this times their depth are not joined"));
  e.edge_baseline = static_cast<float>(
      number(s, "edges.baseline", e.edge_baseline, "span a concave crease or a fold is measured over, metres"));
  e.concavity_tolerance_degrees = static_cast<float>(
      number(s, "edges.concavity_tolerance_deg", e.concavity_tolerance_degrees,
             "a concave crease bending more than this separates, degrees"));
  e.min_crease_depth = static_cast<float>(number(s, "edges.min_crease_depth", e.min_crease_depth,
                                                 "a crease shallower than this (metres behind its chord) is ignored"));
  e.fold_angle_degrees = static_cast<float>(number(s, "edges.fold_angle_deg", e.fold_angle_degrees,
                                                   "any turn of the normals beyond this separates, degrees"));
  e.min_region_pixels = static_cast<int>(integer(s, "edges.min_region_pixels", e.min_region_pixels,
                                                 "smaller regions join a neighbour instead of standing alone"));
  p.convexity_split = s.declare("convexity.split", gpipm::ParameterValue(p.convexity_split),
                                "split clusters where the surface turns concave (stacked or touching objects)")
                          .get<bool>();
  p.supervoxel_resolution = static_cast<float>(
      number(s, "convexity.voxel_resolution", p.supervoxel_resolution, "supervoxel voxel size, metres"));
  p.supervoxel_seed_resolution = static_cast<float>(
      number(s, "convexity.seed_resolution", p.supervoxel_seed_resolution, "supervoxel seed spacing, metres"));
  p.concavity_tolerance_degrees = static_cast<float>(number(
      s, "convexity.concavity_tolerance_deg", p.concavity_tolerance_degrees, "a joint more concave than this separates"));
  p.min_segment_supervoxels = static_cast<int>(integer(s, "convexity.min_segment_supervoxels", p.min_segment_supervoxels,
                                                       "smaller patches merge into a neighbour"));
  p.min_segment_fraction = static_cast<float>(
      number(s, "convexity.min_segment_fraction", p.min_segment_fraction,
             "a patch with less than this share of its cluster stays with the largest patch"));
  p.validate();
  return p;
}

std::string declare_workspace_frame(gpipm::ParameterStore& s) {
  return text(s, "workspace.frame", "",
              "frame of the workspace box, looked up on /tf for each cloud; empty: the cloud's own frame");
}

SegmentationParameters declare_table_segmenter_parameters(gpipm::ParameterStore& s) {
  SegmentationParameters p = declare_segmentation_parameters(s);
  (void)declare_workspace_frame(s);
  return p;
}

Pooling parse_pooling(const std::string& name) {
  if (name == "max") return Pooling::max;
  if (name == "sum") return Pooling::sum;
  throw std::invalid_argument("parameter pooling must be 'max' or 'sum', got '" + name + "'");
}

DescriptionParameters declare_description_parameters(gpipm::ParameterStore& s) {
  DescriptionParameters p;
  p.codebook = text(s, "codebook", "", "codebook file (gpipm segment --learn-codebook); required");
  p.fpfh.normal_radius = static_cast<float>(
      number(s, "normal_radius", p.fpfh.normal_radius, "neighbourhood radius of the surface normals, metres"));
  p.fpfh.feature_radius =
      static_cast<float>(number(s, "feature_radius", p.fpfh.feature_radius, "FPFH neighbourhood radius, metres"));
  p.fpfh.feature_spacing = static_cast<float>(number(
      s, "feature_spacing", p.fpfh.feature_spacing, "one FPFH per cell of this size, metres (0 = at every point)"));
  p.fpfh.threads = static_cast<int>(integer(s, "threads", p.fpfh.threads, "OpenMP threads (0 = all cores)"));
  p.pooling = parse_pooling(text(s, "pooling", "max", "max (the thesis's) or sum pooling of the word assignments"));
  p.voxel_size = static_cast<float>(
      number(s, "voxel_size", p.voxel_size, "voxel grid applied to each object's points before FPFH (0 = off)"));
  if (!(p.voxel_size >= 0) || !std::isfinite(p.voxel_size))
    throw std::invalid_argument("parameter voxel_size must be >= 0, got " + std::to_string(p.voxel_size));
  p.fpfh.validate();
  return p;
}

}  // namespace gpipm::perception
