#include "gpipm_perception/surface_edge_segmentation.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace gpipm_perception {

using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

namespace {

// Union-find over pixels, by size, with path halving.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }
  uint32_t find(uint32_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void join(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }
  uint32_t size(uint32_t a) { return size_[find(a)]; }

 private:
  std::vector<uint32_t> parent_, size_;
};

// Per-pixel unit normals (towards the camera) of the candidate surface, from central differences of the points
// averaged over a box; zero where the neighbourhood is missing.
std::vector<Eigen::Vector3f> smoothed_normals(const Cloud& cloud, const std::vector<uint8_t>& candidate, int half,
                                              std::vector<Eigen::Vector3f>& smoothed) {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  cv::Mat x(h, w, CV_32F, cv::Scalar(0)), y(h, w, CV_32F, cv::Scalar(0)), z(h, w, CV_32F, cv::Scalar(0)),
      m(h, w, CV_32F, cv::Scalar(0));
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const size_t i = static_cast<size_t>(r) * w + c;
      if (!candidate[i]) continue;
      x.at<float>(r, c) = cloud[i].x, y.at<float>(r, c) = cloud[i].y, z.at<float>(r, c) = cloud[i].z;
      m.at<float>(r, c) = 1;
    }
  const cv::Size box(2 * half + 1, 2 * half + 1);
  for (cv::Mat* image : {&x, &y, &z, &m}) cv::boxFilter(*image, *image, -1, box, cv::Point(-1, -1), false);
  smoothed.assign(cloud.size(), Eigen::Vector3f::Zero());
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const size_t i = static_cast<size_t>(r) * w + c;
      const float n = m.at<float>(r, c);
      if (candidate[i] && n > 0) smoothed[i] = Eigen::Vector3f(x.at<float>(r, c), y.at<float>(r, c), z.at<float>(r, c)) / n;
    }
  std::vector<Eigen::Vector3f> normals(cloud.size(), Eigen::Vector3f::Zero());
  const int k = std::max(1, half);
  for (int r = k; r < h - k; ++r)
    for (int c = k; c < w - k; ++c) {
      const size_t i = static_cast<size_t>(r) * w + c;
      if (!candidate[i]) continue;
      const size_t left = i - k, right = i + k, up = i - static_cast<size_t>(k) * w, down = i + static_cast<size_t>(k) * w;
      if (!candidate[left] || !candidate[right] || !candidate[up] || !candidate[down]) continue;
      Eigen::Vector3f n = (smoothed[right] - smoothed[left]).cross(smoothed[down] - smoothed[up]);
      const float norm = n.norm();
      if (!(norm > 0)) continue;
      n /= norm;
      if (n.dot(smoothed[i]) > 0) n = -n;
      normals[i] = n;
    }
  return normals;
}

}  // namespace

float focal_length_pixels(const Cloud& cloud) {
  if (!cloud.isOrganized() || cloud.width < 2) return 0;
  std::vector<float> steps;
  for (uint32_t r = 0; r < cloud.height; r += 8)
    for (uint32_t c = 0; c + 1 < cloud.width; c += 8) {
      const auto& a = cloud.at(c, r);
      const auto& b = cloud.at(c + 1, r);
      if (!std::isfinite(a.z) || !std::isfinite(b.z) || a.z <= 0 || b.z <= 0) continue;
      const float step = b.x / b.z - a.x / a.z;
      if (step > 0) steps.push_back(1.0f / step);
    }
  if (steps.size() < 10) return 0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

std::vector<pcl::Indices> segment_surface_edges(const Cloud& cloud, const std::vector<uint8_t>& candidate,
                                                const SurfaceEdgeParameters& P) {
  if (!cloud.isOrganized() || cloud.height < 2)
    throw std::invalid_argument("surface-edge segmentation needs an organized cloud (width x height pixels)");
  if (candidate.size() != cloud.size())
    throw std::invalid_argument("candidate mask has " + std::to_string(candidate.size()) + " entries for " +
                                std::to_string(cloud.size()) + " points");
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  std::vector<Eigen::Vector3f> smoothed;
  const std::vector<Eigen::Vector3f> normals = smoothed_normals(cloud, candidate, P.smoothing_pixels, smoothed);
  const float focal = focal_length_pixels(cloud);
  const float cos_fold = std::cos(P.fold_angle_degrees * static_cast<float>(M_PI) / 180.0f);

  const auto continuous = [&](size_t a, size_t b) {
    return (cloud[a].getVector3fMap() - cloud[b].getVector3fMap()).norm() <= P.depth_jump * cloud[a].z;
  };
  // Creases: a pixel whose point lies behind the chord between the points `reach` pixels before and after it (along
  // the rows, along the columns) sits in a concave valley; checked at two scales, for narrow and wide faces.
  const float crease_sine = std::sin(0.5f * P.concavity_tolerance_degrees * static_cast<float>(M_PI) / 180.0f);
  const auto crease = [&](size_t i, int r, int c, int dr, int dc) {
    const int base = focal > 0 ? std::clamp(static_cast<int>(std::lround(0.5f * P.edge_baseline * focal / cloud[i].z)), 1, 12) : 2;
    for (const int reach : {base, 3 * base}) {
      const int r0 = r - dr * reach, c0 = c - dc * reach, r1 = r + dr * reach, c1 = c + dc * reach;
      if (r0 < 0 || c0 < 0 || r1 >= h || c1 >= w) continue;
      const size_t p = static_cast<size_t>(r0) * w + c0, q = static_cast<size_t>(r1) * w + c1;
      if (!candidate[p] || !candidate[q]) continue;
      const Eigen::Vector3f& x = smoothed[i];
      const Eigen::Vector3f& a = smoothed[p];
      const Eigen::Vector3f& b = smoothed[q];
      const float half_span = 0.5f * (b - a).norm();
      if ((a - x).norm() > P.depth_jump * x.z() * reach || (b - x).norm() > P.depth_jump * x.z() * reach) continue;
      const float behind = x.norm() - (0.5f * (a + b)).norm();
      if (behind > crease_sine * half_span) return true;
    }
    return false;
  };
  const auto folds = [&](size_t a, int r, int c, int dr, int dc) {
    const int reach = focal > 0 ? std::clamp(static_cast<int>(std::lround(0.5f * P.edge_baseline * focal / cloud[a].z)), 1, 12) : 2;
    const int r0 = r - dr * reach, c0 = c - dc * reach, r1 = r + dr * (reach + 1), c1 = c + dc * (reach + 1);
    if (r0 < 0 || c0 < 0 || r1 >= h || c1 >= w) return false;
    const size_t p = static_cast<size_t>(r0) * w + c0, q = static_cast<size_t>(r1) * w + c1;
    if (!candidate[p] || !candidate[q]) return false;
    const Eigen::Vector3f& np = normals[p];
    const Eigen::Vector3f& nq = normals[q];
    return !np.isZero() && !nq.isZero() && np.dot(nq) < cos_fold;
  };
  std::vector<uint8_t> creased(cloud.size(), 0);  // bit 0: along the row, bit 1: along the column
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const size_t i = static_cast<size_t>(r) * w + c;
      if (!candidate[i]) continue;
      creased[i] = static_cast<uint8_t>((crease(i, r, c, 0, 1) ? 1 : 0) | (crease(i, r, c, 1, 0) ? 2 : 0));
    }

  DisjointSets sets(cloud.size());
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const size_t a = static_cast<size_t>(r) * w + c;
      if (!candidate[a]) continue;
      for (const auto& [dr, dc, bit] : {std::tuple<int, int, uint8_t>{0, 1, 1}, {1, 0, 2}}) {
        if (r + dr >= h || c + dc >= w) continue;
        const size_t b = static_cast<size_t>(r + dr) * w + c + dc;
        if (!candidate[b] || !continuous(a, b) || (creased[a] & bit) || (creased[b] & bit) || folds(a, r, c, dr, dc))
          continue;
        sets.join(static_cast<uint32_t>(a), static_cast<uint32_t>(b));
      }
    }

  // Regions big enough to stand alone; every other candidate pixel waits to be claimed.
  std::vector<int32_t> region(cloud.size(), -1);
  std::vector<int32_t> id_of_root(cloud.size(), -1);
  int32_t regions = 0;
  std::deque<size_t> frontier;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (!candidate[i]) continue;
    const uint32_t root = sets.find(static_cast<uint32_t>(i));
    if (static_cast<int>(sets.size(root)) < P.min_region_pixels) continue;
    if (id_of_root[root] < 0) id_of_root[root] = regions++;
    region[i] = id_of_root[root];
    frontier.push_back(i);
  }
  // Breadth-first growth into the unclaimed pixels through continuous depth: edge bands and small fragments go to
  // the region nearest in the image.
  while (!frontier.empty()) {
    const size_t a = frontier.front();
    frontier.pop_front();
    const int r = static_cast<int>(a / w), c = static_cast<int>(a % w);
    for (const auto& [dr, dc] : {std::pair<int, int>{0, 1}, {1, 0}, {0, -1}, {-1, 0}}) {
      const int rr = r + dr, cc = c + dc;
      if (rr < 0 || cc < 0 || rr >= h || cc >= w) continue;
      const size_t b = static_cast<size_t>(rr) * w + cc;
      if (!candidate[b] || region[b] >= 0 || !continuous(a, b)) continue;
      region[b] = region[a];
      frontier.push_back(b);
    }
  }
  std::vector<pcl::Indices> out(static_cast<size_t>(regions));
  for (size_t i = 0; i < cloud.size(); ++i)
    if (region[i] >= 0) out[static_cast<size_t>(region[i])].push_back(static_cast<pcl::index_t>(i));
  return out;
}

}  // namespace gpipm_perception
