#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "gpipm_perception/surface_edge_segmentation.hpp"

using namespace gpipm::perception;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

namespace {

struct Box {
  Eigen::Vector3f lo, hi;
};

// A 640x480 depth camera (f = 525 px) at the origin looking along z, y down; a table at y = 0.3 and axis-aligned
// boxes on it, ray-cast without noise. Marks the pixels more than 5 mm above the table as candidates.
Cloud render(const std::vector<Box>& boxes, std::vector<uint8_t>& candidate) {
  Cloud cloud(640, 480);
  candidate.assign(cloud.size(), 0);
  const float f = 525, nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3f d((u - 319.5f) / f, (v - 239.5f) / f, 1.0f);
      float t = d.y() > 0 ? 0.3f / d.y() : std::numeric_limits<float>::infinity();
      for (const auto& b : boxes) {
        float t0 = 0, t1 = std::numeric_limits<float>::infinity();
        for (int a = 0; a < 3; ++a) {
          const float x0 = b.lo[a] / d[a], x1 = b.hi[a] / d[a];
          t0 = std::max(t0, std::min(x0, x1)), t1 = std::min(t1, std::max(x0, x1));
        }
        if (t0 <= t1 && t0 < t) t = t0;
      }
      auto& p = cloud.at(u, v);
      if (!std::isfinite(t) || t * d.z() > 3) {
        p.x = p.y = p.z = nan;
        continue;
      }
      p.getVector3fMap() = t * d;
      candidate[static_cast<size_t>(v) * 640 + u] = p.y < 0.295f;
    }
  return cloud;
}

}  // namespace

TEST(SurfaceEdges, ABoxIsOneRegionAndABoxOnABoxTwo) {
  std::vector<uint8_t> candidate;
  const Box bottom{{-0.15f, 0.2f, 1.0f}, {0.15f, 0.3f, 1.3f}};
  const Cloud one = render({bottom}, candidate);
  // Its front and top meet at a convex edge: one region.
  EXPECT_EQ(segment_surface_edges(one, candidate, SurfaceEdgeParameters{}).size(), 1u);

  // A smaller box standing on it, set back: its front meets the lower top in a concave crease, with no depth jump.
  const Box top{{-0.06f, 0.12f, 1.1f}, {0.06f, 0.2f, 1.2f}};
  const Cloud two = render({bottom, top}, candidate);
  const auto regions = segment_surface_edges(two, candidate, SurfaceEdgeParameters{});
  ASSERT_EQ(regions.size(), 2u);
  // Each region is one box: the upper box's pixels (y above 0.2) in one, the lower's in the other.
  for (const auto& r : regions) {
    size_t upper = 0;
    for (const auto i : r) upper += two[static_cast<size_t>(i)].y < 0.199f;
    EXPECT_TRUE(upper < r.size() / 20 || upper > r.size() * 19 / 20) << upper << " of " << r.size();
  }
  size_t covered = 0, candidates = 0;
  for (const auto& r : regions) covered += r.size();
  for (const auto c : candidate) candidates += c;
  EXPECT_GT(covered, candidates * 95 / 100) << "the crease band goes back to the regions";

  // With a tolerance beyond the crease's 90 degrees they stay one.
  SurfaceEdgeParameters lenient;
  lenient.concavity_tolerance_degrees = 179;
  lenient.fold_angle_degrees = 180;
  EXPECT_EQ(segment_surface_edges(two, candidate, lenient).size(), 1u);
}

TEST(SurfaceEdges, TwoBoxesApartInDepthAreTwoRegions) {
  std::vector<uint8_t> candidate;
  const Cloud c = render({{{-0.2f, 0.15f, 1.0f}, {-0.02f, 0.3f, 1.1f}}, {{-0.05f, 0.1f, 1.3f}, {0.2f, 0.3f, 1.4f}}},
                         candidate);
  EXPECT_EQ(segment_surface_edges(c, candidate, SurfaceEdgeParameters{}).size(), 2u);
}

TEST(SurfaceEdges, RefusesWhatItCannotSegment) {
  Cloud flat(100, 1);
  EXPECT_THROW(segment_surface_edges(flat, std::vector<uint8_t>(100, 1), SurfaceEdgeParameters{}), std::invalid_argument);
  Cloud image(20, 10);
  EXPECT_THROW(segment_surface_edges(image, std::vector<uint8_t>(5, 1), SurfaceEdgeParameters{}), std::invalid_argument);
  EXPECT_TRUE(segment_surface_edges(image, std::vector<uint8_t>(200, 0), SurfaceEdgeParameters{}).empty());
}
