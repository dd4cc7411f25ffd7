#include "gpipm_perception/fpfh_features.hpp"

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "gpipm_perception/grid_search.hpp"

namespace gpipm_perception {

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

Eigen::MatrixXf FpfhFeatures::compute(const Cloud& scene, const pcl::Indices& object) const {
  if (object.empty()) return Eigen::MatrixXf(0, kFpfhBins);
  const float rn = parameters_.normal_radius, rf = parameters_.feature_radius;

  // Only the scene around the object matters: points within rf of it need normals (they are the FPFH
  // neighbours), and their normals need the points within rn of those.
  Eigen::Array3f lo = Eigen::Array3f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
  for (const auto i : object) {
    if (i < 0 || static_cast<size_t>(i) >= scene.size())
      throw std::out_of_range("FPFH object index " + std::to_string(i) + " outside the scene of " +
                              std::to_string(scene.size()) + " points");
    if (!scene[i].getArray3fMap().allFinite()) continue;  // such a point has no feature
    lo = lo.min(scene[i].getArray3fMap());
    hi = hi.max(scene[i].getArray3fMap());
  }
  if (!(lo <= hi).all()) return Eigen::MatrixXf(0, kFpfhBins);
  auto surface = pcl::make_shared<Cloud>();
  pcl::Indices scene_to_surface(scene.size(), -1);
  auto needs_normal = pcl::make_shared<pcl::Indices>();  // into surface
  for (size_t i = 0; i < scene.size(); ++i) {
    const Eigen::Array3f p = scene[i].getArray3fMap();
    if (!p.allFinite() || (p < lo - (rf + rn)).any() || (p > hi + (rf + rn)).any()) continue;
    const int s = static_cast<int>(surface->size());
    surface->push_back(scene[i]);
    scene_to_surface[i] = s;
    if ((p >= lo - rf).all() && (p <= hi + rf).all()) needs_normal->push_back(s);
  }

  pcl::PointCloud<pcl::Normal> normals;
  {
    auto tree = pcl::make_shared<GridSearch>(rn);
    tree->setInputCloud(surface);
    pcl::NormalEstimationOMP<pcl::PointXYZRGBA, pcl::Normal> estimation(parameters_.threads);
    estimation.setInputCloud(surface);
    estimation.setIndices(needs_normal);
    estimation.setSearchMethod(tree);
    estimation.setRadiusSearch(rn);
    estimation.setViewPoint(0, 0, 0);
    estimation.compute(normals);
  }

  // FPFH over the points that got a normal (a NaN normal would put garbage into the neighbours' histograms),
  // thinned to one per feature_spacing cell; object points are offered first so that they represent their cells.
  std::vector<int> normal_of(surface->size(), -1);  // surface index -> row of `normals`
  for (size_t k = 0; k < needs_normal->size(); ++k) {
    const pcl::Normal& n = normals[k];
    if (std::isfinite(n.normal_x) && std::isfinite(n.normal_y) && std::isfinite(n.normal_z))
      normal_of[(*needs_normal)[k]] = static_cast<int>(k);
  }
  std::vector<bool> is_object(surface->size(), false);
  for (const auto i : object)
    if (scene_to_surface[i] >= 0) is_object[scene_to_surface[i]] = true;
  auto with_normal = pcl::make_shared<Cloud>();
  auto with_normal_normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  auto rows = pcl::make_shared<pcl::Indices>();
  std::unordered_set<uint64_t> taken_cells;
  const float inverse_spacing = parameters_.feature_spacing > 0 ? 1.0f / parameters_.feature_spacing : 0.0f;
  const auto take = [&](int s) {
    if (normal_of[s] < 0) return;
    if (inverse_spacing > 0) {
      const Eigen::Array3f c = ((*surface)[s].getArray3fMap() * inverse_spacing).floor();
      const auto bits = [](float v) { return static_cast<uint64_t>(static_cast<int64_t>(v) + (1 << 20)) & 0x1fffff; };
      if (!taken_cells.insert(bits(c.x()) | (bits(c.y()) << 21) | (bits(c.z()) << 42)).second) return;
    }
    if (is_object[s]) rows->push_back(static_cast<int>(with_normal->size()));
    with_normal->push_back((*surface)[s]);
    with_normal_normals->push_back(normals[normal_of[s]]);
  };
  for (const auto i : object)
    if (scene_to_surface[i] >= 0) take(scene_to_surface[i]);
  for (const auto s : *needs_normal)
    if (!is_object[s]) take(s);
  if (rows->empty()) return Eigen::MatrixXf(0, kFpfhBins);

  pcl::PointCloud<pcl::FPFHSignature33> histograms;
  {
    auto tree = pcl::make_shared<GridSearch>(rf);
    tree->setInputCloud(with_normal);
    pcl::FPFHEstimationOMP<pcl::PointXYZRGBA, pcl::Normal, pcl::FPFHSignature33> estimation(parameters_.threads);
    estimation.setInputCloud(with_normal);
    estimation.setInputNormals(with_normal_normals);
    estimation.setIndices(rows);
    estimation.setSearchMethod(tree);
    estimation.setRadiusSearch(rf);
    estimation.compute(histograms);
  }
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

}  // namespace gpipm_perception
