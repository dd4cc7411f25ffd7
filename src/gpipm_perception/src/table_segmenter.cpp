#include "gpipm_perception/table_segmenter.hpp"

#include <pcl/common/common.h>
#include <pcl/common/io.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/convexity_split.hpp"
#include "gpipm_perception/grid_search.hpp"
#include "gpipm_perception/surface_edge_segmentation.hpp"

namespace gpipm::perception {

using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

const char* to_string(SegmentationStatus status) {
  switch (status) {
    case SegmentationStatus::ok: return "ok";
    case SegmentationStatus::empty_input: return "empty_input";
    case SegmentationStatus::no_points_in_workspace: return "no_points_in_workspace";
    case SegmentationStatus::no_plane: return "no_plane";
    case SegmentationStatus::no_objects: return "no_objects";
  }
  return "unknown";
}

double TableSegmentation::total_milliseconds() const {
  double total = 0;
  for (const auto& s : stage_times) total += s.milliseconds;
  return total;
}

namespace {

template <typename T>
std::string str(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

std::string str(const Eigen::Vector3f& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

[[noreturn]] void reject(const std::string& name, const std::string& value, const std::string& rule) {
  throw std::invalid_argument("segmentation parameter " + name + " = " + value + ": " + rule);
}

// Times consecutive stages into the result.
class StageClock {
 public:
  explicit StageClock(std::vector<StageTime>& out) : out_(out), start_(std::chrono::steady_clock::now()) {}
  void stage(const char* name) {
    const auto now = std::chrono::steady_clock::now();
    out_.push_back({name, std::chrono::duration<double, std::milli>(now - start_).count()});
    start_ = now;
  }

 private:
  std::vector<StageTime>& out_;
  std::chrono::steady_clock::time_point start_;
};

// The voxel PCL's VoxelGrid puts a point in (same float arithmetic), packed into one key.
struct VoxelKey {
  float inverse_leaf;
  uint64_t operator()(const pcl::PointXYZRGBA& p) const {
    const auto cell = [this](float c) {
      return static_cast<uint64_t>(static_cast<int64_t>(std::floor(c * inverse_leaf)) + (int64_t{1} << 20)) &
             ((uint64_t{1} << 21) - 1);
    };
    return cell(p.x) | (cell(p.y) << 21) | (cell(p.z) << 42);
  }
};

// A shared pointer that does not own: PCL's algorithms take their input that way.
Cloud::ConstPtr borrow(const Cloud& cloud) { return Cloud::ConstPtr(&cloud, [](const Cloud*) {}); }


// Every second pixel of every second row: what the image path's voxel grid is made of.
bool on_sampling_grid(pcl::index_t i, uint32_t width) {
  return ((static_cast<uint32_t>(i) / width) | (static_cast<uint32_t>(i) % width)) % 2 == 0;
}

// The voxel of TableSegmentation::downsampled each point falls in, for the points of a segment.
class VoxelLookup {
 public:
  VoxelLookup(const Cloud& down, float voxel_size) : key_{voxel_size > 0 ? 1.0f / voxel_size : 0.0f} {
    if (voxel_size <= 0) return;
    index_.reserve(down.size());
    for (size_t v = 0; v < down.size(); ++v) index_.emplace(key_(down[v]), static_cast<int>(v));
  }
  // Voxels of the points (sorted, unique). The grid was made of every second pixel of every second row, so those
  // pixels find every voxel the points have.
  pcl::Indices voxels_of(const Cloud& cloud, const pcl::Indices& points) const {
    pcl::Indices out;
    out.reserve(points.size() / 4 + 1);
    for (const auto i : points) {
      if (!on_sampling_grid(i, cloud.width)) continue;
      const auto it = index_.find(key_(cloud[i]));
      if (it != index_.end()) out.push_back(it->second);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  VoxelKey key_;
  std::unordered_map<uint64_t, int> index_;
};

// Whether a point lies over the table's convex hull (its projection on the plane inside the polygon).
class OverHull {
 public:
  OverHull(const Cloud& hull, const Eigen::Vector4f& plane) {
    const Eigen::Vector3f n = plane.head<3>();
    u_ = n.unitOrthogonal();
    v_ = n.cross(u_);
    for (const auto& p : hull) corners_.emplace_back(u_.dot(p.getVector3fMap()), v_.dot(p.getVector3fMap()));
    double area = 0;
    for (size_t k = 0; k < corners_.size(); ++k) {
      const auto& a = corners_[k];
      const auto& b = corners_[(k + 1) % corners_.size()];
      area += static_cast<double>(a.x() * b.y() - b.x() * a.y());
    }
    sign_ = area >= 0 ? 1.0f : -1.0f;
  }
  bool operator()(const Eigen::Vector3f& p) const {
    const Eigen::Vector2f q(u_.dot(p), v_.dot(p));
    for (size_t k = 0; k < corners_.size(); ++k) {
      const Eigen::Vector2f& a = corners_[k];
      const Eigen::Vector2f& b = corners_[(k + 1) % corners_.size()];
      const Eigen::Vector2f e = b - a, d = q - a;
      if (sign_ * (e.x() * d.y() - e.y() * d.x()) < 0) return false;
    }
    return true;
  }

 private:
  Eigen::Vector3f u_, v_;
  std::vector<Eigen::Vector2f> corners_;
  float sign_ = 1;
};

// Organized clouds: every workspace pixel over the hull in the object height range, segmented where the surface
// breaks (surface_edge_segmentation.hpp), at full resolution.
std::vector<SegmentedObject> segment_in_image(const Cloud& cloud, const pcl::Indices& workspace, const Cloud& down,
                                              const Eigen::Vector4f& plane, const Cloud& hull,
                                              const SegmentationParameters& P, StageClock& clock) {
  const OverHull over_hull(hull, plane);
  std::vector<uint8_t> candidate(cloud.size(), 0);
  for (const auto i : workspace) {
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    const float h = p.dot(plane.head<3>()) + plane[3];
    candidate[static_cast<size_t>(i)] = h >= P.min_object_height && h <= P.max_object_height && over_hull(p);
  }
  clock.stage("above_table");
  std::vector<pcl::Indices> regions = segment_surface_edges(cloud, candidate, P.edges);
  clock.stage("surface_edges");
  const VoxelLookup voxels(down, P.voxel_size);
  std::vector<SegmentedObject> out;
  for (auto& r : regions) {
    if (r.size() < P.min_cluster_points || r.size() > P.max_cluster_points) continue;
    SegmentedObject o;
    o.indices = std::move(r);
    if (P.voxel_size > 0) {
      o.voxel_indices = voxels.voxels_of(cloud, o.indices);
    } else {  // the downsampled cloud is the workspace points, in order
      for (const auto i : o.indices)
        o.voxel_indices.push_back(
            static_cast<pcl::index_t>(std::lower_bound(workspace.begin(), workspace.end(), i) - workspace.begin()));
    }
    out.push_back(std::move(o));
  }
  clock.stage("voxel_lookup");
  return out;
}

// 6. Points of the downsampled cloud above the table inside the prism over the hull.
pcl::PointIndices::Ptr prism_points(const Cloud::ConstPtr& down, const Cloud::Ptr& hull,
                                    const SegmentationParameters& P) {
  auto prism = pcl::make_shared<pcl::PointIndices>();
  pcl::ExtractPolygonalPrismData<pcl::PointXYZRGBA> extract;
  extract.setInputCloud(down);
  extract.setInputPlanarHull(hull);
  extract.setHeightLimits(P.min_object_height, P.max_object_height);
  extract.setViewPoint(0, 0, 0);
  extract.segment(*prism);
  return prism;
}

// 7. Euclidean clusters of the prism points (sizes are checked at full resolution later).
std::vector<pcl::PointIndices> euclidean_clusters(const Cloud::ConstPtr& down, const pcl::PointIndices::Ptr& prism,
                                                  const SegmentationParameters& P) {
  std::vector<pcl::PointIndices> clusters;
  if (prism->indices.empty()) return clusters;
  auto tree = pcl::make_shared<GridSearch>(P.cluster_tolerance);
  tree->setInputCloud(down, pcl::make_shared<pcl::Indices>(prism->indices));
  pcl::EuclideanClusterExtraction<pcl::PointXYZRGBA> ec;
  ec.setClusterTolerance(P.cluster_tolerance);
  ec.setMinClusterSize(1);
  ec.setMaxClusterSize(std::numeric_limits<int>::max());
  ec.setSearchMethod(tree);
  ec.setInputCloud(down);
  ec.setIndices(prism);
  ec.extract(clusters);
  return clusters;
}

// A cluster back at full resolution: its points in the input cloud and the voxel each of them fell in.
struct FullResolutionCluster {
  SegmentedObject object;
  std::vector<int> point_voxels;
};

// 8. Every workspace point in the height range whose voxel belongs to a cluster.
std::vector<FullResolutionCluster> to_full_resolution(const Cloud& cloud, const pcl::Indices& workspace,
                                                      const Cloud& down, const std::vector<pcl::PointIndices>& clusters,
                                                      const Eigen::Vector4f& plane, const SegmentationParameters& P) {
  std::vector<FullResolutionCluster> out(clusters.size());
  if (P.voxel_size <= 0) {  // the downsampled cloud is the workspace points, in order
    for (size_t c = 0; c < clusters.size(); ++c)
      for (const auto v : clusters[c].indices) {
        out[c].object.indices.push_back(workspace[v]);
        out[c].point_voxels.push_back(v);
      }
    return out;
  }
  const VoxelKey key{1.0f / P.voxel_size};
  std::unordered_map<uint64_t, std::pair<uint32_t, int>> voxel_by_key;  // -> (cluster, voxel)
  for (size_t c = 0; c < clusters.size(); ++c)
    for (const auto v : clusters[c].indices) voxel_by_key.emplace(key(down[v]), std::make_pair(uint32_t(c), int(v)));
  for (const auto i : workspace) {
    const float h = cloud[i].getVector3fMap().dot(plane.head<3>()) + plane[3];
    if (!(h >= P.min_object_height && h <= P.max_object_height)) continue;
    const auto it = voxel_by_key.find(key(cloud[i]));
    if (it == voxel_by_key.end()) continue;
    out[it->second.first].object.indices.push_back(i);
    out[it->second.first].point_voxels.push_back(it->second.second);
  }
  return out;
}

// A cluster kept whole: its voxels are those of its points.
SegmentedObject whole(FullResolutionCluster&& c) {
  std::vector<int> voxels = std::move(c.point_voxels);
  std::sort(voxels.begin(), voxels.end());
  voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
  c.object.voxel_indices.assign(voxels.begin(), voxels.end());
  return std::move(c.object);
}

// A cluster split into parts: a voxel goes with the part that holds most of its points.
std::vector<SegmentedObject> split_into(const FullResolutionCluster& c, std::vector<pcl::Indices>&& parts) {
  std::unordered_map<pcl::index_t, size_t> part_of;
  for (size_t k = 0; k < parts.size(); ++k)
    for (const auto i : parts[k]) part_of.emplace(i, k);
  std::unordered_map<int, std::vector<size_t>> votes;  // voxel -> points per part
  for (size_t j = 0; j < c.object.indices.size(); ++j) {
    const auto it = part_of.find(c.object.indices[j]);
    if (it == part_of.end()) continue;
    auto& v = votes[c.point_voxels[j]];
    v.resize(parts.size(), 0);
    ++v[it->second];
  }
  std::vector<SegmentedObject> split(parts.size());
  for (size_t k = 0; k < parts.size(); ++k) split[k].indices = std::move(parts[k]);
  for (const auto& [voxel, counts] : votes)
    split[static_cast<size_t>(std::max_element(counts.begin(), counts.end()) - counts.begin())]
        .voxel_indices.push_back(voxel);
  for (auto& o : split) {
    std::sort(o.indices.begin(), o.indices.end());
    std::sort(o.voxel_indices.begin(), o.voxel_indices.end());
  }
  return split;
}

// 8b. Convexity split of every cluster in the size range, when convexity_split is on.
std::vector<SegmentedObject> split_concave(const Cloud& cloud, std::vector<FullResolutionCluster>&& clusters,
                                           const SegmentationParameters& P) {
  std::vector<SegmentedObject> segments;
  for (auto& c : clusters) {
    const size_t n = c.object.indices.size();
    std::vector<pcl::Indices> parts;
    if (P.convexity_split && n >= P.min_cluster_points && n <= P.max_cluster_points)
      parts = split_by_convexity(cloud, c.object.indices, P);
    if (parts.size() <= 1) {
      segments.push_back(whole(std::move(c)));
      continue;
    }
    for (auto& o : split_into(c, std::move(parts))) segments.push_back(std::move(o));
  }
  return segments;
}

// Any cloud: Euclidean clusters of the downsampled points in the prism over the hull, back at full resolution,
// each split where it turns concave (supervoxels + LCCP) when convexity_split is on.
std::vector<SegmentedObject> cluster_and_split(const Cloud& cloud, const pcl::Indices& workspace,
                                               const Cloud::ConstPtr& down, const Eigen::Vector4f& plane,
                                               const Cloud::Ptr& hull, const SegmentationParameters& P,
                                               StageClock& clock) {
  const auto prism = prism_points(down, hull, P);
  clock.stage("polygonal_prism");
  const auto clusters = euclidean_clusters(down, prism, P);
  clock.stage("clustering");
  auto full = to_full_resolution(cloud, workspace, *down, clusters, plane, P);
  clock.stage("full_resolution");
  auto segments = split_concave(cloud, std::move(full), P);
  clock.stage("convexity_split");
  return segments;
}

// One TableSegmenter::segment call as named stages, in order. A stage that returns false has set the result's
// status and message: the segmentation stops there.
class SegmentationRun {
 public:
  SegmentationRun(const Cloud& cloud, const SegmentationParameters& P, TableSegmentation& result)
      : cloud_(cloud), P_(P), result_(result), clock_(result.stage_times), input_(borrow(cloud)),
        image_path_(P.surface_edges && cloud.isOrganized() && cloud.height > 1) {}

  bool remove_nan();
  bool crop_workspace();
  void voxel_grid();
  bool fit_plane();
  bool convex_hull();
  void find_objects();

 private:
  pcl::IndicesPtr voxel_grid_input() const;
  void keep_table_points();
  void describe_objects(std::vector<SegmentedObject>&& candidates);
  void report_objects(size_t candidates_found);

  const Cloud& cloud_;
  const SegmentationParameters& P_;
  TableSegmentation& result_;
  StageClock clock_;
  const Cloud::ConstPtr input_;
  const bool image_path_;  // organised cloud with surface edges: objects found in the image (segment_in_image)
  pcl::IndicesPtr finite_ = pcl::make_shared<pcl::Indices>();
  pcl::IndicesPtr workspace_ = pcl::make_shared<pcl::Indices>();
  pcl::PointIndices plane_inliers_;
  Eigen::Vector4f plane_ = Eigen::Vector4f::Zero();
  Cloud::Ptr hull_ = pcl::make_shared<Cloud>();
};

// 1. NaN removal (indices, so that everything stays addressable in the input cloud). Not
// pcl::removeNaNFromPointCloud: it trusts is_dense, and a cloud that claims it wrongly would pass its NaNs on.
bool SegmentationRun::remove_nan() {
  finite_->reserve(cloud_.size());
  for (size_t i = 0; i < cloud_.size(); ++i) {
    const auto& p = cloud_[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite_->push_back(static_cast<pcl::index_t>(i));
  }
  clock_.stage("nan_removal");
  if (!finite_->empty()) return true;
  result_.status = SegmentationStatus::empty_input;
  result_.message = cloud_.empty() ? "the cloud has no points"
                                   : "all " + std::to_string(cloud_.size()) + " points of the cloud are NaN";
  return false;
}

// 2. Workspace box, in the workspace frame.
bool SegmentationRun::crop_workspace() {
  pcl::CropBox<pcl::PointXYZRGBA> crop;
  crop.setInputCloud(input_);
  crop.setIndices(finite_);
  crop.setMin(P_.workspace_min.homogeneous());
  crop.setMax(P_.workspace_max.homogeneous());
  crop.setTransform(Eigen::Affine3f(P_.camera_to_workspace.matrix()));
  crop.filter(*workspace_);
  clock_.stage("workspace_crop");
  if (!workspace_->empty()) return true;
  result_.status = SegmentationStatus::no_points_in_workspace;
  result_.message = "none of the " + std::to_string(finite_->size()) + " finite points lies in the workspace box " +
                    str(P_.workspace_min) + " - " + str(P_.workspace_max);
  return false;
}

// The image path uses the voxel grid for the table's RANSAC only, so it takes every second pixel of every second
// row: a 5 mm voxel spans two pixels or more up to 1.3 m from a VGA depth camera, and the grid costs a quarter.
pcl::IndicesPtr SegmentationRun::voxel_grid_input() const {
  if (!image_path_ || P_.voxel_size <= 0) return workspace_;
  auto grid_input = pcl::make_shared<pcl::Indices>();
  grid_input->reserve(workspace_->size() / 4 + 1);
  for (const auto i : *workspace_)
    if (on_sampling_grid(i, cloud_.width)) grid_input->push_back(i);
  return grid_input;
}

// 3. Voxel grid (each output point is the centroid of the input points in one voxel).
void SegmentationRun::voxel_grid() {
  Cloud& down = *result_.downsampled;
  if (P_.voxel_size > 0) {
    const pcl::IndicesPtr grid_input = voxel_grid_input();
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D(cloud_, *grid_input, lo, hi);
    const double cells = (std::floor((hi.x() - lo.x()) / P_.voxel_size) + 1) *
                         (std::floor((hi.y() - lo.y()) / P_.voxel_size) + 1) *
                         (std::floor((hi.z() - lo.z()) / P_.voxel_size) + 1);
    if (cells > static_cast<double>(std::numeric_limits<int32_t>::max()))
      throw std::invalid_argument("segmentation parameter voxel_size = " + str(P_.voxel_size) +
                                  ": too small for the workspace points' extent (" +
                                  str(Eigen::Vector3f((hi - lo).head<3>())) + " m), more than 2^31 voxels");
    pcl::VoxelGrid<pcl::PointXYZRGBA> grid;
    grid.setInputCloud(input_);
    grid.setIndices(grid_input);
    grid.setLeafSize(P_.voxel_size, P_.voxel_size, P_.voxel_size);
    grid.filter(down);
  } else {
    pcl::copyPointCloud(cloud_, *workspace_, down);
  }
  clock_.stage("voxel_grid");
}

// 4. Table plane by RANSAC (optionally only planes near the expected orientation), then its points.
bool SegmentationRun::fit_plane() {
  const Cloud& down = *result_.downsampled;
  pcl::ModelCoefficients coefficients;
  if (down.size() >= 3) {
    pcl::SACSegmentation<pcl::PointXYZRGBA> sac;
    sac.setOptimizeCoefficients(true);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setDistanceThreshold(P_.plane_distance);
    sac.setMaxIterations(P_.plane_max_iterations);
    if (P_.expected_plane_normal) {
      sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
      sac.setAxis(P_.camera_to_workspace.linear().transpose() * P_.expected_plane_normal->normalized());
      sac.setEpsAngle(P_.max_plane_angle);
    } else {
      sac.setModelType(pcl::SACMODEL_PLANE);
    }
    sac.setInputCloud(result_.downsampled);
    sac.segment(plane_inliers_, coefficients);
  }
  clock_.stage("plane_ransac");
  const size_t needed = std::max<size_t>(3, static_cast<size_t>(std::ceil(P_.min_plane_fraction * down.size())));
  if (coefficients.values.size() != 4 || plane_inliers_.indices.size() < needed) {
    result_.status = SegmentationStatus::no_plane;
    result_.message = "no plane" + std::string(P_.expected_plane_normal ? " near the expected normal" : "") +
                      ": the best has " + std::to_string(plane_inliers_.indices.size()) + " of " +
                      std::to_string(down.size()) + " points within " + str(P_.plane_distance) +
                      " m, at least " + std::to_string(needed) + " needed (min_plane_fraction " +
                      str(P_.min_plane_fraction) + ")";
    return false;
  }
  const auto& c = coefficients.values;
  plane_ = Eigen::Vector4f(c[0], c[1], c[2], c[3]);
  plane_ /= plane_.head<3>().norm();
  if (plane_[3] < 0) plane_ = -plane_;  // the sensor (origin) is at distance d: make it positive
  result_.plane = plane_;
  keep_table_points();
  return true;
}

// Table points at full resolution.
void SegmentationRun::keep_table_points() {
  for (const auto i : *workspace_) {
    if (std::abs(cloud_[i].getVector3fMap().dot(plane_.head<3>()) + plane_[3]) <= P_.plane_distance)
      result_.table_indices.push_back(i);
  }
  clock_.stage("table_points");
}

// 5. Convex hull of the inliers projected onto the plane.
bool SegmentationRun::convex_hull() {
  auto projected = pcl::make_shared<Cloud>();
  pcl::copyPointCloud(*result_.downsampled, plane_inliers_, *projected);
  for (auto& p : projected->points) {
    const float h = p.getVector3fMap().dot(plane_.head<3>()) + plane_[3];
    p.getVector3fMap() -= h * plane_.head<3>();
  }
  pcl::ConvexHull<pcl::PointXYZRGBA> chull;
  chull.setDimension(2);
  chull.setInputCloud(projected);
  chull.reconstruct(*hull_);
  clock_.stage("convex_hull");
  if (hull_->size() < 3) {
    result_.status = SegmentationStatus::no_plane;
    result_.message = "the plane's " + std::to_string(plane_inliers_.indices.size()) +
                      " inliers do not span an area (convex hull of " + std::to_string(hull_->size()) + " points)";
    return false;
  }
  pcl::copyPointCloud(*hull_, result_.hull);
  return true;
}

// 6.-8. The candidate segments over the table, in the image or as clusters; 9. the objects among them.
void SegmentationRun::find_objects() {
  std::vector<SegmentedObject> candidates =
      image_path_ ? segment_in_image(cloud_, *workspace_, *result_.downsampled, plane_, *hull_, P_, clock_)
                  : cluster_and_split(cloud_, *workspace_, result_.downsampled, plane_, hull_, P_, clock_);
  const size_t candidates_found = candidates.size();
  describe_objects(std::move(candidates));
  report_objects(candidates_found);
}

// 9. Size limits, centroid, box; nearest first. The table keeps none of the objects' points.
void SegmentationRun::describe_objects(std::vector<SegmentedObject>&& candidates) {
  candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                  [&](const SegmentedObject& o) {
                                    return o.indices.size() < P_.min_cluster_points ||
                                           o.indices.size() > P_.max_cluster_points;
                                  }),
                   candidates.end());
  // Each object's box on its own: objects in parallel (OpenMP).
#pragma omp parallel for schedule(dynamic)
  for (size_t k = 0; k < candidates.size(); ++k) {
    SegmentedObject& o = candidates[k];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto i : o.indices) sum += cloud_[i].getVector3fMap().cast<double>();
    o.centroid = (sum / static_cast<double>(o.indices.size())).cast<float>();
    o.box = fit_oriented_box(cloud_, o.indices, plane_);
    o.height_above_table = o.box.centre.dot(plane_.head<3>()) + plane_[3] + o.box.extents.z() / 2;
  }
  result_.objects = std::move(candidates);
  std::sort(result_.objects.begin(), result_.objects.end(), [](const SegmentedObject& a, const SegmentedObject& b) {
    return a.centroid.squaredNorm() < b.centroid.squaredNorm();
  });
  // An object's lowest points (min_object_height up to plane_distance) are its own, not the table's.
  std::vector<bool> in_object(cloud_.size(), false);
  for (const auto& o : result_.objects)
    for (const auto i : o.indices) in_object[i] = true;
  auto& table = result_.table_indices;
  table.erase(std::remove_if(table.begin(), table.end(), [&](pcl::index_t i) { return in_object[i]; }), table.end());
  clock_.stage("object_boxes");
}

void SegmentationRun::report_objects(size_t candidates_found) {
  const std::string table_points = std::to_string(result_.table_indices.size());
  if (result_.objects.empty()) {
    result_.status = SegmentationStatus::no_objects;
    result_.message = "table found (" + table_points + " points), but no object: " +
                      std::to_string(candidates_found) + " candidate segments, none with " +
                      std::to_string(P_.min_cluster_points) + " - " + std::to_string(P_.max_cluster_points) +
                      " points";
  } else {
    result_.status = SegmentationStatus::ok;
    result_.message = std::to_string(result_.objects.size()) + " object(s) on a table of " + table_points + " points";
  }
}

}  // namespace

void SegmentationParameters::validate() const {
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(workspace_min[a]) || !std::isfinite(workspace_max[a]))
      reject("workspace_min/workspace_max", str(workspace_min) + " / " + str(workspace_max), "must be finite");
    if (workspace_min[a] >= workspace_max[a])
      reject("workspace_min", str(workspace_min), "must be below workspace_max " + str(workspace_max) +
                                                        " on every axis");
  }
  if (!camera_to_workspace.matrix().allFinite()) reject("camera_to_workspace", "(non-finite)", "must be finite");
  if (!std::isfinite(voxel_size) || voxel_size < 0) reject("voxel_size", str(voxel_size), "must be >= 0 (0 = off)");
  if (voxel_size > 0 && voxel_size < 0.001f)
    reject("voxel_size", str(voxel_size), "must be 0 (off) or at least 0.001 m");
  if (!(plane_distance > 0) || !std::isfinite(plane_distance))
    reject("plane_distance", str(plane_distance), "must be > 0");
  if (plane_max_iterations < 1) reject("plane_max_iterations", str(plane_max_iterations), "must be >= 1");
  if (expected_plane_normal &&
      (!expected_plane_normal->allFinite() || expected_plane_normal->norm() < 1e-6f))
    reject("expected_plane_normal", str(*expected_plane_normal), "must be a finite non-zero direction");
  if (!(max_plane_angle > 0) || max_plane_angle > static_cast<float>(M_PI / 2))
    reject("max_plane_angle", str(max_plane_angle), "must be in (0, pi/2] radians");
  if (!(min_plane_fraction >= 0) || min_plane_fraction > 1)
    reject("min_plane_fraction", str(min_plane_fraction), "must be in [0, 1]");
  if (!std::isfinite(min_object_height) || min_object_height < 0)
    reject("min_object_height", str(min_object_height), "must be >= 0");
  if (!std::isfinite(max_object_height) || max_object_height <= min_object_height)
    reject("max_object_height", str(max_object_height),
           "must be above min_object_height " + str(min_object_height));
  if (!(cluster_tolerance > 0) || !std::isfinite(cluster_tolerance))
    reject("cluster_tolerance", str(cluster_tolerance), "must be > 0");
  if (convexity_split) {
    if (!(supervoxel_resolution > 0) || !std::isfinite(supervoxel_resolution))
      reject("supervoxel_resolution", str(supervoxel_resolution), "must be > 0");
    if (!(supervoxel_seed_resolution > supervoxel_resolution) || !std::isfinite(supervoxel_seed_resolution))
      reject("supervoxel_seed_resolution", str(supervoxel_seed_resolution),
             "must exceed supervoxel_resolution " + str(supervoxel_resolution));
    if (!(concavity_tolerance_degrees >= 0) || concavity_tolerance_degrees > 90)
      reject("concavity_tolerance_degrees", str(concavity_tolerance_degrees), "must be in [0, 90]");
    if (min_segment_supervoxels < 0)
      reject("min_segment_supervoxels", str(min_segment_supervoxels), "must be >= 0");
    if (!(min_segment_fraction >= 0) || min_segment_fraction >= 1)
      reject("min_segment_fraction", str(min_segment_fraction), "must be in [0, 1)");
  }
  if (surface_edges) {
    if (edges.smoothing_pixels < 0 || edges.smoothing_pixels > 10)
      reject("edges.smoothing_pixels", str(edges.smoothing_pixels), "must be in [0, 10]");
    if (!(edges.depth_jump > 0) || !std::isfinite(edges.depth_jump))
      reject("edges.depth_jump", str(edges.depth_jump), "must be > 0");
    if (!(edges.edge_baseline > 0) || !std::isfinite(edges.edge_baseline))
      reject("edges.baseline", str(edges.edge_baseline), "must be > 0");
    if (!(edges.concavity_tolerance_degrees > 0) || edges.concavity_tolerance_degrees >= 180)
      reject("edges.concavity_tolerance_deg", str(edges.concavity_tolerance_degrees), "must be in (0, 180)");
    if (!(edges.fold_angle_degrees > 0) || edges.fold_angle_degrees > 180)
      reject("edges.fold_angle_deg", str(edges.fold_angle_degrees), "must be in (0, 180] (180 = never)");
    if (!(edges.min_crease_depth >= 0) || !std::isfinite(edges.min_crease_depth))
      reject("edges.min_crease_depth", str(edges.min_crease_depth), "must be >= 0");
    if (edges.min_region_pixels < 1) reject("edges.min_region_pixels", str(edges.min_region_pixels), "must be >= 1");
  }
  if (min_cluster_points < 1) reject("min_cluster_points", str(min_cluster_points), "must be >= 1");
  if (max_cluster_points < min_cluster_points)
    reject("max_cluster_points", str(max_cluster_points),
           "must be >= min_cluster_points " + str(min_cluster_points));
}

TableSegmenter::TableSegmenter(SegmentationParameters parameters) : parameters_(std::move(parameters)) {
  parameters_.validate();
}

TableSegmentation TableSegmenter::segment(const Cloud& cloud) const {
  if (cloud.size() != static_cast<size_t>(cloud.width) * cloud.height)
    throw CloudError("cloud has " + std::to_string(cloud.size()) + " points but width " +
                     std::to_string(cloud.width) + " x height " + std::to_string(cloud.height));
  TableSegmentation result;
  result.downsampled = pcl::make_shared<Cloud>();
  SegmentationRun run(cloud, parameters_, result);
  if (!run.remove_nan() || !run.crop_workspace()) return result;
  run.voxel_grid();
  if (!run.fit_plane() || !run.convex_hull()) return result;
  run.find_objects();
  return result;
}

}  // namespace gpipm::perception
