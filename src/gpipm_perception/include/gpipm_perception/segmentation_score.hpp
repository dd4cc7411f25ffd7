#pragma once
// Scoring an object segmentation against per-point ground truth (the mOSD convention: label 0 no depth, 1-9 the
// table, every label from 20 up one object). The measure is the one the clutter issue fixes, so that figures from
// different runs and methods compare:
//   - a ground-truth object is a label >= 20 held by at least 50 points;
//   - it is found when one segment overlaps it with IoU >= 0.5;
//   - recall = found / objects; precision = segments that found an object / segments;
//   - a segment is under-segmenting when it covers more than 10 % of each of two or more objects;
//   - an object is over-segmented when two or more segments each cover more than 10 % of it;
//   - mean IoU is the mean over the objects of their best IoU.
#include <sensor_msgs/msg/point_cloud2.hpp>

#include <pcl/types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gpipm::perception {

struct ScoreRules {
  uint32_t min_object_label = 20;
  std::size_t min_object_points = 50;
  double match_iou = 0.5;
  double cover_share = 0.1;  // "covers more than 10 %" of an object
};

struct ObjectMatch {
  uint32_t label = 0;
  std::size_t points = 0;
  double best_iou = 0;
  int best_segment = -1;  // index into the segments, -1 when no segment touches it
};

struct SegmentationScore {
  std::size_t objects = 0, segments = 0, found = 0, matched_segments = 0, under_segmented = 0, over_segmented = 0;
  double iou_sum = 0;
  std::vector<ObjectMatch> matches;      // per ground-truth object (empty after +=)
  std::vector<bool> segment_matched;     // per segment: it found an object
  std::vector<bool> segment_under;       // per segment: it covers two or more objects

  double recall() const;
  double precision() const;
  double mean_iou() const;
  // Totals over scenes; the per-object and per-segment lists are not kept.
  SegmentationScore& operator+=(const SegmentationScore& other);
};

// The ground truth of a labelled cloud: one label per point from its "label" field (UINT32, INT32, UINT16 or
// UINT8). Throws CloudError naming `what` when the cloud has no such field.
std::vector<uint32_t> ground_truth_labels(const sensor_msgs::msg::PointCloud2& cloud, const std::string& what);

// Throws std::invalid_argument when a segment index is outside the labels or a point is in two segments.
SegmentationScore score_segmentation(const std::vector<uint32_t>& labels, const std::vector<pcl::Indices>& segments,
                                     const ScoreRules& rules = {});

}  // namespace gpipm::perception
