#include "gpipm_perception/surface_edge_segmentation.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <stdexcept>

namespace gpipm::perception {

using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

namespace {

// Union-find over pixels, by size, with path halving, in storage the caller keeps (see Scratch).
class DisjointSets {
 public:
  DisjointSets(std::vector<uint32_t>& parent, std::vector<uint32_t>& size, size_t n) : parent_(parent), size_(size) {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), 0);
    size_.assign(n, 1);
  }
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
  std::vector<uint32_t>& parent_;
  std::vector<uint32_t>& size_;
};

// Per direction and pixel: how concave the surface is (crease strength) and whether it folds.
struct Breaks {
  std::vector<float> strength[2];
  std::vector<uint8_t> fold[2];
};

// Per direction, the pixels where the surface breaks: a crease stronger than the tolerance, or a fold.
struct BreakMask {
  std::vector<uint8_t> along[2];
};

// Every per-pixel buffer of one segmentation, kept per thread from one call to the next: a VGA image needs some
// 25 MB of them, and glibc would map and fault them in afresh each time (measured: 47 ms instead of 6 ms per
// simulated scene in a process without gpipm's runtime heap settings).
struct Scratch {
  Cloud box;
  std::vector<uint8_t> candidate;
  cv::Mat x, y, z, m;
  std::vector<Eigen::Vector3f> smoothed, normals;
  Breaks breaks;
  BreakMask mask;
  std::vector<uint32_t> parent, set_size;
  std::vector<int32_t> region, id_of_root;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Per-pixel unit normals (towards the camera) of the candidate surface, from central differences of the points
// averaged over a box; zero where the neighbourhood is missing. Fills scratch.smoothed and scratch.normals.
void smoothed_normals(const Cloud& cloud, const std::vector<uint8_t>& candidate, int half, Scratch& k) {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  for (cv::Mat* image : {&k.x, &k.y, &k.z, &k.m}) {
    image->create(h, w, CV_32F);
    image->setTo(0);
  }
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const size_t i = static_cast<size_t>(r) * w + c;
      if (!candidate[i]) continue;
      k.x.at<float>(r, c) = cloud[i].x, k.y.at<float>(r, c) = cloud[i].y, k.z.at<float>(r, c) = cloud[i].z;
      k.m.at<float>(r, c) = 1;
    }
  const cv::Size box(2 * half + 1, 2 * half + 1);
  for (cv::Mat* image : {&k.x, &k.y, &k.z, &k.m}) cv::boxFilter(*image, *image, -1, box, cv::Point(-1, -1), false);
  std::vector<Eigen::Vector3f>& smoothed = k.smoothed;
  smoothed.assign(cloud.size(), Eigen::Vector3f::Zero());
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const size_t i = static_cast<size_t>(r) * w + c;
      const float n = k.m.at<float>(r, c);
      if (candidate[i] && n > 0)
        smoothed[i] = Eigen::Vector3f(k.x.at<float>(r, c), k.y.at<float>(r, c), k.z.at<float>(r, c)) / n;
    }
  std::vector<Eigen::Vector3f>& normals = k.normals;
  normals.assign(cloud.size(), Eigen::Vector3f::Zero());
  const int d = std::max(1, half);
  for (int r = d; r < h - d; ++r)
    for (int c = d; c < w - d; ++c) {
      const size_t i = static_cast<size_t>(r) * w + c;
      if (!candidate[i]) continue;
      const size_t left = i - d, right = i + d, up = i - static_cast<size_t>(d) * w, down = i + static_cast<size_t>(d) * w;
      if (!candidate[left] || !candidate[right] || !candidate[up] || !candidate[down]) continue;
      Eigen::Vector3f n = (smoothed[right] - smoothed[left]).cross(smoothed[down] - smoothed[up]);
      const float norm = n.norm();
      if (!(norm > 0)) continue;
      n /= norm;
      if (n.dot(smoothed[i]) > 0) n = -n;
      normals[i] = n;
    }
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

namespace {

// What the stages share: the cloud as an image, its smoothed points and normals, the camera's focal length.
struct SurfaceImage {
  const Cloud& cloud;
  const std::vector<uint8_t>& candidate;
  const SurfaceEdgeParameters& P;
  int w, h;
  float focal;
  const std::vector<Eigen::Vector3f>& smoothed;
  const std::vector<Eigen::Vector3f>& normals;

  size_t at(int r, int c) const { return static_cast<size_t>(r) * static_cast<size_t>(w) + static_cast<size_t>(c); }
  bool inside(int r, int c) const { return r >= 0 && c >= 0 && r < h && c < w; }
  bool continuous(size_t a, size_t b) const {
    return (cloud[a].getVector3fMap() - cloud[b].getVector3fMap()).norm() <= P.depth_jump * cloud[a].z;
  }
  // Pixels spanning half the baseline at this pixel's depth.
  int reach(size_t i) const {
    return focal > 0 ? std::clamp(static_cast<int>(std::lround(0.5f * P.edge_baseline * focal / cloud[i].z)), 1, 12) : 2;
  }
};

// How concave the surface is at pixel i along (dr, dc): how far its point lies behind the chord between the points
// `reach` before and after it, over half the chord's length (the sine of half the bend), at two scales for narrow
// and wide faces; 0 when convex or not measurable.
float crease_strength(const SurfaceImage& s, size_t i, int r, int c, int dr, int dc, int base) {
  float strongest = 0;
  for (const int reach : {base, 3 * base}) {
    const int r0 = r - dr * reach, c0 = c - dc * reach, r1 = r + dr * reach, c1 = c + dc * reach;
    if (!s.inside(r0, c0) || !s.inside(r1, c1)) continue;
    const size_t p = s.at(r0, c0), q = s.at(r1, c1);
    if (!s.candidate[p] || !s.candidate[q]) continue;
    const Eigen::Vector3f& x = s.smoothed[i];
    const Eigen::Vector3f& a = s.smoothed[p];
    const Eigen::Vector3f& b = s.smoothed[q];
    const float limit = s.P.depth_jump * x.z() * static_cast<float>(reach);
    if ((a - x).norm() > limit || (b - x).norm() > limit) continue;
    const float half_span = 0.5f * (b - a).norm();
    if (!(half_span > 0)) continue;
    const float behind = x.norm() - (0.5f * (a + b)).norm();
    if (behind < s.P.min_crease_depth) continue;  // a groove, a seam or a lid's rim, not a joint between objects
    strongest = std::max(strongest, behind / half_span);
  }
  return strongest;
}

// Whether the normals a baseline apart across the edge from i along (dr, dc) turn by more than the fold angle.
bool folds(const SurfaceImage& s, int r, int c, int dr, int dc, int reach, float cos_fold) {
  const int r0 = r - dr * reach, c0 = c - dc * reach, r1 = r + dr * (reach + 1), c1 = c + dc * (reach + 1);
  if (!s.inside(r0, c0) || !s.inside(r1, c1)) return false;
  const size_t p = s.at(r0, c0), q = s.at(r1, c1);
  if (!s.candidate[p] || !s.candidate[q]) return false;
  const Eigen::Vector3f& np = s.normals[p];
  const Eigen::Vector3f& nq = s.normals[q];
  return !np.isZero() && !nq.isZero() && np.dot(nq) < cos_fold;
}

constexpr int kDirections[2][2] = {{0, 1}, {1, 0}};  // along the row, along the column

void measure_breaks(const SurfaceImage& s, Breaks& b) {
  const float cos_fold = std::cos(s.P.fold_angle_degrees * static_cast<float>(M_PI) / 180.0f);
  for (int d = 0; d < 2; ++d) {
    b.strength[d].assign(s.cloud.size(), 0.0f);
    b.fold[d].assign(s.cloud.size(), 0);
  }
  // The costliest stage, and every pixel on its own: rows in parallel (OpenMP; the machine's cores).
#pragma omp parallel for schedule(static)
  for (int r = 0; r < s.h; ++r)
    for (int c = 0; c < s.w; ++c) {
      const size_t i = s.at(r, c);
      if (!s.candidate[i]) continue;
      const int reach = s.reach(i);
      for (int d = 0; d < 2; ++d) {
        b.strength[d][i] = crease_strength(s, i, r, c, kDirections[d][0], kDirections[d][1], reach);
        b.fold[d][i] = folds(s, r, c, kDirections[d][0], kDirections[d][1], reach, cos_fold);
      }
    }
}

// Visits every pair of 4-neighbouring candidate pixels with continuous depth once: f(a, b, direction).
template <class F>
void for_each_joint(const SurfaceImage& s, F&& f) {
  for (int r = 0; r < s.h; ++r)
    for (int c = 0; c < s.w; ++c) {
      const size_t a = s.at(r, c);
      if (!s.candidate[a]) continue;
      for (int d = 0; d < 2; ++d) {
        const int rr = r + kDirections[d][0], cc = c + kDirections[d][1];
        if (!s.inside(rr, cc)) continue;
        const size_t b = s.at(rr, cc);
        if (s.candidate[b] && s.continuous(a, b)) f(a, b, d);
      }
    }
}

void break_mask(const SurfaceImage& s, const Breaks& b, float sine, BreakMask& m) {
  for (int d = 0; d < 2; ++d) {
    m.along[d].assign(s.cloud.size(), 0);
    for (size_t i = 0; i < s.cloud.size(); ++i) m.along[d][i] = s.candidate[i] && (b.strength[d][i] > sine || b.fold[d][i]);
  }
}

// Connected components of the pixels joined where the surface does not break; components of min_seed pixels or
// more are regions, every other pixel (break bands, specks) goes to the region it reaches first through continuous
// depth. Leaves a region per pixel (-1: none) in k.region.
void grow_regions(const SurfaceImage& s, const BreakMask& broken, int min_seed, Scratch& k) {
  DisjointSets sets(k.parent, k.set_size, s.cloud.size());
  std::vector<int32_t>& region = k.region;
  for_each_joint(s, [&](size_t a, size_t q, int d) {
    if (!broken.along[d][a] && !broken.along[d][q]) sets.join(static_cast<uint32_t>(a), static_cast<uint32_t>(q));
  });
  region.assign(s.cloud.size(), -1);
  std::vector<int32_t>& id_of_root = k.id_of_root;
  id_of_root.assign(s.cloud.size(), -1);
  int32_t regions = 0;
  std::deque<size_t> frontier;
  for (size_t i = 0; i < s.cloud.size(); ++i) {
    if (!s.candidate[i]) continue;
    const uint32_t root = sets.find(static_cast<uint32_t>(i));
    if (static_cast<int>(sets.size(root)) < min_seed) continue;
    if (id_of_root[root] < 0) id_of_root[root] = regions++;
    region[i] = id_of_root[root];
    frontier.push_back(i);
  }
  while (!frontier.empty()) {
    const size_t a = frontier.front();
    frontier.pop_front();
    const int r = static_cast<int>(a / static_cast<size_t>(s.w)), c = static_cast<int>(a % static_cast<size_t>(s.w));
    for (const auto& [dr, dc] : {std::pair<int, int>{0, 1}, {1, 0}, {0, -1}, {-1, 0}}) {
      if (!s.inside(r + dr, c + dc)) continue;
      const size_t q = s.at(r + dr, c + dc);
      if (!s.candidate[q] || region[q] >= 0 || !s.continuous(a, q)) continue;
      region[q] = region[a];
      frontier.push_back(q);
    }
  }
}

// The stages on one image (the box around the candidates cut out of the cloud).
std::vector<pcl::Indices> segment_image(const Cloud& cloud, const std::vector<uint8_t>& candidate, float focal,
                                        const SurfaceEdgeParameters& P, Scratch& k) {
  smoothed_normals(cloud, candidate, P.smoothing_pixels, k);
  const SurfaceImage s{cloud, candidate, P, static_cast<int>(cloud.width), static_cast<int>(cloud.height), focal,
                       k.smoothed, k.normals};
  measure_breaks(s, k.breaks);
  const float sine = std::sin(0.5f * P.concavity_tolerance_degrees * static_cast<float>(M_PI) / 180.0f);
  break_mask(s, k.breaks, sine, k.mask);
  grow_regions(s, k.mask, P.min_region_pixels, k);
  std::map<int32_t, pcl::Indices> by_region;
  for (size_t i = 0; i < cloud.size(); ++i)
    if (k.region[i] >= 0) by_region[k.region[i]].push_back(static_cast<pcl::index_t>(i));
  std::vector<pcl::Indices> out;
  for (auto& [id, indices] : by_region) out.push_back(std::move(indices));
  return out;
}

}  // namespace

std::vector<pcl::Indices> segment_surface_edges(const Cloud& cloud, const std::vector<uint8_t>& candidate,
                                                const SurfaceEdgeParameters& P) {
  if (!cloud.isOrganized() || cloud.height < 2)
    throw std::invalid_argument("surface-edge segmentation needs an organized cloud (width x height pixels)");
  if (candidate.size() != cloud.size())
    throw std::invalid_argument("candidate mask has " + std::to_string(candidate.size()) + " entries for " +
                                std::to_string(cloud.size()) + " points");
  // Objects cover a fraction of the image: the stages run on the box around the candidates (with a margin for the
  // smoothing), which saves most of the per-pixel memory and its page faults.
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  int r0 = h, r1 = -1, c0 = w, c1 = -1;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      if (candidate[static_cast<size_t>(r) * w + c]) r0 = std::min(r0, r), r1 = std::max(r1, r), c0 = std::min(c0, c), c1 = std::max(c1, c);
  if (r1 < 0) return {};
  const int margin = 2 * P.smoothing_pixels + 2;
  r0 = std::max(0, r0 - margin), c0 = std::max(0, c0 - margin);
  r1 = std::min(h - 1, r1 + margin), c1 = std::min(w - 1, c1 + margin);
  const int bw = c1 - c0 + 1, bh = r1 - r0 + 1;
  Scratch& k = scratch();
  Cloud& box = k.box;
  box.resize(static_cast<size_t>(bw) * static_cast<size_t>(bh));
  box.width = static_cast<uint32_t>(bw);
  box.height = static_cast<uint32_t>(bh);
  box.is_dense = false;
  std::vector<uint8_t>& box_candidate = k.candidate;
  box_candidate.resize(box.size());
  for (int r = 0; r < bh; ++r)
    for (int c = 0; c < bw; ++c) {
      const size_t from = static_cast<size_t>(r + r0) * w + static_cast<size_t>(c + c0), to = static_cast<size_t>(r) * bw + c;
      box[to] = cloud[from];
      box_candidate[to] = candidate[from];
    }
  std::vector<pcl::Indices> regions = segment_image(box, box_candidate, focal_length_pixels(cloud), P, k);
  for (auto& indices : regions)
    for (auto& i : indices)
      i = static_cast<pcl::index_t>((static_cast<size_t>(i) / bw + r0) * w + static_cast<size_t>(i) % bw + c0);
  return regions;
}

}  // namespace gpipm::perception
