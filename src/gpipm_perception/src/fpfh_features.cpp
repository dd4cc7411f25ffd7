#include "gpipm_perception/fpfh_features.hpp"

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "gpipm_perception/grid_search.hpp"

namespace gpipm::perception {

using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

void FpfhParameters::validate() const {
  if (!(normal_radius > 0) || !std::isfinite(normal_radius))
    throw std::invalid_argument("FPFH parameter normal_radius = " + std::to_string(normal_radius) + ": must be > 0");
  if (!(feature_radius > normal_radius) || !std::isfinite(feature_radius))
    throw std::invalid_argument("FPFH parameter feature_radius = " + std::to_string(feature_radius) +
                                ": must exceed normal_radius " + std::to_string(normal_radius));
  if (!(feature_spacing >= 0) || !std::isfinite(feature_spacing))
    throw std::invalid_argument("FPFH parameter feature_spacing = " + std::to_string(feature_spacing) +
                                ": must be >= 0 (0 = every point)");
  if (threads < 0) throw std::invalid_argument("FPFH parameter threads = " + std::to_string(threads) + ": must be >= 0");
}

FpfhFeatures::FpfhFeatures(FpfhParameters parameters) : parameters_(parameters) { parameters_.validate(); }

namespace {

// The scene around one object: only points within rf of it need normals (they are the FPFH neighbours), and
// their normals need the points within rn of those.
struct Surface {
  Cloud::Ptr cloud = pcl::make_shared<Cloud>();
  pcl::Indices scene_to_surface;
  pcl::IndicesPtr needs_normal = pcl::make_shared<pcl::Indices>();  // into cloud
};

// The object's bounding box over its finite points; false when it has none. Throws for an index off the scene.
bool object_bounds(const Cloud& scene, const pcl::Indices& object, Eigen::Array3f& lo, Eigen::Array3f& hi) {
  lo = Eigen::Array3f::Constant(std::numeric_limits<float>::infinity());
  hi = -lo;
  for (const auto i : object) {
    if (i < 0 || static_cast<size_t>(i) >= scene.size())
      throw std::out_of_range("FPFH object index " + std::to_string(i) + " outside the scene of " +
                              std::to_string(scene.size()) + " points");
    if (!scene[i].getArray3fMap().allFinite()) continue;  // such a point has no feature
    lo = lo.min(scene[i].getArray3fMap());
    hi = hi.max(scene[i].getArray3fMap());
  }
  return (lo <= hi).all();
}

Surface surface_around(const Cloud& scene, const Eigen::Array3f& lo, const Eigen::Array3f& hi, float rn, float rf) {
  Surface out;
  out.scene_to_surface.assign(scene.size(), -1);
  for (size_t i = 0; i < scene.size(); ++i) {
    const Eigen::Array3f p = scene[i].getArray3fMap();
    if (!p.allFinite() || (p < lo - (rf + rn)).any() || (p > hi + (rf + rn)).any()) continue;
    const int s = static_cast<int>(out.cloud->size());
    out.cloud->push_back(scene[i]);
    out.scene_to_surface[i] = s;
    if ((p >= lo - rf).all() && (p <= hi + rf).all()) out.needs_normal->push_back(s);
  }
  return out;
}

pcl::PointCloud<pcl::Normal> surface_normals(const Surface& surface, float rn, int threads) {
  pcl::PointCloud<pcl::Normal> normals;
  auto tree = pcl::make_shared<GridSearch>(rn);
  tree->setInputCloud(surface.cloud);
  pcl::NormalEstimationOMP<pcl::PointXYZRGBA, pcl::Normal> estimation(threads);
  estimation.setInputCloud(surface.cloud);
  estimation.setIndices(surface.needs_normal);
  estimation.setSearchMethod(tree);
  estimation.setRadiusSearch(rn);
  estimation.setViewPoint(0, 0, 0);
  estimation.compute(normals);
  return normals;
}

// The points the FPFH runs over, with their normals; rows: the object's among them.
struct FeaturePoints {
  Cloud::Ptr cloud = pcl::make_shared<Cloud>();
  pcl::PointCloud<pcl::Normal>::Ptr normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl::IndicesPtr rows = pcl::make_shared<pcl::Indices>();
};

// The feature_spacing cell of each point taken: a point in a cell already taken is left out.
class SpacingCells {
 public:
  explicit SpacingCells(float spacing) : inverse_(spacing > 0 ? 1.0f / spacing : 0.0f) {}
  bool take(const pcl::PointXYZRGBA& p) {
    if (inverse_ <= 0) return true;
    const Eigen::Array3f c = (p.getArray3fMap() * inverse_).floor();
    const auto bits = [](float v) { return static_cast<uint64_t>(static_cast<int64_t>(v) + (1 << 20)) & 0x1fffff; };
    return taken_.insert(bits(c.x()) | (bits(c.y()) << 21) | (bits(c.z()) << 42)).second;
  }

 private:
  float inverse_;
  std::unordered_set<uint64_t> taken_;
};

// The points that got a normal (a NaN normal would put garbage into the neighbours' histograms), thinned to one per
// feature_spacing cell; object points are offered first so that they represent their cells.
FeaturePoints feature_points(const Surface& surface, const pcl::PointCloud<pcl::Normal>& normals,
                             const pcl::Indices& object, float feature_spacing) {
  const Cloud& cloud = *surface.cloud;
  std::vector<int> normal_of(cloud.size(), -1);  // surface index -> row of `normals`
  for (size_t k = 0; k < surface.needs_normal->size(); ++k) {
    const pcl::Normal& n = normals[k];
    if (std::isfinite(n.normal_x) && std::isfinite(n.normal_y) && std::isfinite(n.normal_z))
      normal_of[(*surface.needs_normal)[k]] = static_cast<int>(k);
  }
  std::vector<bool> is_object(cloud.size(), false);
  for (const auto i : object)
    if (surface.scene_to_surface[i] >= 0) is_object[surface.scene_to_surface[i]] = true;
  FeaturePoints out;
  SpacingCells cells(feature_spacing);
  const auto take = [&](int s) {
    if (normal_of[s] < 0 || !cells.take(cloud[s])) return;
    if (is_object[s]) out.rows->push_back(static_cast<int>(out.cloud->size()));
    out.cloud->push_back(cloud[s]);
    out.normals->push_back(normals[normal_of[s]]);
  };
  for (const auto i : object)
    if (surface.scene_to_surface[i] >= 0) take(surface.scene_to_surface[i]);
  for (const auto s : *surface.needs_normal)
    if (!is_object[s]) take(s);
  return out;
}

// The FPFH of the rows, one histogram a row; rows with a non-finite histogram are left out.
Eigen::MatrixXf histograms(const FeaturePoints& points, float rf, int threads) {
  pcl::PointCloud<pcl::FPFHSignature33> histograms;
  auto tree = pcl::make_shared<GridSearch>(rf);
  tree->setInputCloud(points.cloud);
  pcl::FPFHEstimationOMP<pcl::PointXYZRGBA, pcl::Normal, pcl::FPFHSignature33> estimation(threads);
  estimation.setInputCloud(points.cloud);
  estimation.setInputNormals(points.normals);
  estimation.setIndices(points.rows);
  estimation.setSearchMethod(tree);
  estimation.setRadiusSearch(rf);
  estimation.compute(histograms);
  Eigen::MatrixXf features(histograms.size(), kFpfhBins);
  Eigen::Index kept = 0;
  for (const auto& h : histograms) {
    const Eigen::Map<const Eigen::Matrix<float, 1, kFpfhBins>> row(h.histogram);
    if (!row.allFinite()) continue;
    features.row(kept++) = row;
  }
  features.conservativeResize(kept, kFpfhBins);
  return features;
}

}  // namespace

Eigen::MatrixXf FpfhFeatures::compute(const Cloud& scene, const pcl::Indices& object) const {
  if (object.empty()) return Eigen::MatrixXf(0, kFpfhBins);
  const float rn = parameters_.normal_radius, rf = parameters_.feature_radius;
  Eigen::Array3f lo, hi;
  if (!object_bounds(scene, object, lo, hi)) return Eigen::MatrixXf(0, kFpfhBins);
  const Surface surface = surface_around(scene, lo, hi, rn, rf);
  const auto normals = surface_normals(surface, rn, parameters_.threads);
  const FeaturePoints points = feature_points(surface, normals, object, parameters_.feature_spacing);
  if (points.rows->empty()) return Eigen::MatrixXf(0, kFpfhBins);
  return histograms(points, rf, parameters_.threads);
}

std::vector<Eigen::MatrixXf> FpfhFeatures::compute(const TableSegmentation& segmentation) const {
  std::vector<Eigen::MatrixXf> out;
  out.reserve(segmentation.objects.size());
  for (const auto& o : segmentation.objects) {
    if (!segmentation.downsampled) {
      out.emplace_back(0, kFpfhBins);
      continue;
    }
    out.push_back(compute(*segmentation.downsampled, o.voxel_indices));
  }
  return out;
}

}  // namespace gpipm::perception
