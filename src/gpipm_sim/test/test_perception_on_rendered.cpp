// The perception library's table segmentation on rendered worlds, scored against the renderer's ground-truth
// ids the way the real mOSD scenes are scored (best IoU per ground-truth object, found at IoU >= 0.5).
#include <gtest/gtest.h>

#include <gpipm_perception/table_segmenter.hpp>

#include <cmath>
#include <cstdio>
#include <map>

#include "gpipm_sim/pcl_cloud.hpp"
#include "gpipm_sim/rgbd_camera.hpp"
#include "gpipm_sim/world_generator.hpp"

using namespace gpipm::sim;

namespace {

struct Score {
  std::size_t gt = 0, segments = 0, found = 0, correct = 0, under = 0;
  double iou_sum = 0;
  std::string detail;
};

// Ground-truth objects are the ids with at least `min_points` valid points in the cloud.
Score score(const RgbdFrame& frame, const gpipm::perception::TableSegmentation& r, std::size_t min_points) {
  Score s;
  std::map<int32_t, std::size_t> size;
  for (std::size_t i = 0; i < frame.depth.size(); ++i) {
    if (frame.object_id[i] > 0 && !std::isnan(frame.depth[i])) ++size[frame.object_id[i]];
  }
  std::vector<std::map<int32_t, std::size_t>> overlap(r.objects.size());
  for (std::size_t k = 0; k < r.objects.size(); ++k) {
    for (const auto i : r.objects[k].indices) {
      if (frame.object_id[i] > 0) ++overlap[k][frame.object_id[i]];
    }
  }
  s.segments = r.objects.size();
  std::vector<bool> matched(r.objects.size(), false);
  for (const auto& [id, n] : size) {
    if (n < min_points) continue;
    ++s.gt;
    double best = 0;
    for (std::size_t k = 0; k < r.objects.size(); ++k) {
      const auto it = overlap[k].find(id);
      const std::size_t inter = it == overlap[k].end() ? 0 : it->second;
      const double iou = double(inter) / double(n + r.objects[k].indices.size() - inter);
      if (iou >= 0.5) matched[k] = true;
      best = std::max(best, iou);
    }
    s.iou_sum += best;
    s.found += best >= 0.5;
    char buf[48];
    std::snprintf(buf, sizeof buf, " %d:%zu@%.2f", id, n, best);
    s.detail += buf;
  }
  for (std::size_t k = 0; k < r.objects.size(); ++k) {
    s.correct += matched[k];
    std::size_t covered = 0;
    for (const auto& [id, inter] : overlap[k]) covered += inter >= size[id] / 10 && size[id] >= min_points;
    s.under += covered >= 2;
  }
  return s;
}

Score run(const char* title, double close_fraction, int objects) {
  const gpipm::perception::SegmentationParameters parameters;
  const gpipm::perception::TableSegmenter segmenter(parameters);
  std::printf("\n%s\n%-6s %3s %5s %5s %7s %9s %5s  best IoU per GT object (id:points@IoU)\n", title, "seed", "GT",
              "segs", "found", "correct", "mean IoU", "under");
  Score all;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    WorldGeneratorOptions options;
    options.close_fraction = close_fraction;
    options.placement_half_size = {0.3, 0.2};  // in view of the default camera
    const World world = generate_world(seed, objects, {}, options);
    RgbdCamera camera({}, default_camera_pose(world.table), DepthNoiseOptions{}, seed);
    const RgbdFrame frame = camera.render(world);
    const auto cloud = to_pcl_cloud(frame.cloud);
    EXPECT_EQ(cloud.width, 640u);
    EXPECT_EQ(cloud.height, 480u);
    const auto result = segmenter.segment(cloud);
    EXPECT_EQ(result.status, gpipm::perception::SegmentationStatus::ok) << result.message;
    const Score s = score(frame, result, parameters.min_cluster_points);
    std::printf("%-6llu %3zu %5zu %5zu %7zu %9.3f %5zu %s\n", static_cast<unsigned long long>(seed), s.gt, s.segments,
                s.found, s.correct, s.gt ? s.iou_sum / double(s.gt) : 0.0, s.under, s.detail.c_str());
    all.gt += s.gt, all.segments += s.segments, all.found += s.found, all.correct += s.correct;
    all.under += s.under, all.iou_sum += s.iou_sum;
  }
  std::printf("overall: %zu GT objects, %zu segments, recall %.2f (IoU >= 0.5), precision %.2f, mean IoU %.3f, "
              "%zu under-segmented\n",
              all.gt, all.segments, double(all.found) / double(std::max<std::size_t>(all.gt, 1)),
              double(all.correct) / double(std::max<std::size_t>(all.segments, 1)),
              all.iou_sum / double(std::max<std::size_t>(all.gt, 1)), all.under);
  return all;
}

}  // namespace

TEST(PerceptionOnRenderedWorlds, SeparatedObjectsAreFound) {
  const Score s = run("rendered worlds, 6 objects apart (noise on, default segmentation parameters):", 0.0, 6);
  ASSERT_GE(s.gt, 25u);
  EXPECT_GE(double(s.found) / double(s.gt), 0.85);
  EXPECT_GE(s.iou_sum / double(s.gt), 0.75);
}

TEST(PerceptionOnRenderedWorlds, ClutteredWorldsAreScored) {
  // Touching and occluding objects: reported for comparison with the real scenes, with a loose floor only.
  const Score s = run("rendered worlds, 8 objects, 40 % placed touching a neighbour:", 0.4, 8);
  ASSERT_GE(s.gt, 30u);
  EXPECT_GE(double(s.found) / double(s.gt), 0.5);
}
