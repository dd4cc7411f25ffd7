#include "gpipm_perception/segmentation_score.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <stdexcept>

#include "gpipm_perception/cloud_io.hpp"

namespace gpipm::perception {

double SegmentationScore::recall() const {
  return objects ? static_cast<double>(found) / static_cast<double>(objects) : 1.0;
}
double SegmentationScore::precision() const {
  return segments ? static_cast<double>(matched_segments) / static_cast<double>(segments) : 1.0;
}
double SegmentationScore::mean_iou() const { return objects ? iou_sum / static_cast<double>(objects) : 1.0; }

SegmentationScore& SegmentationScore::operator+=(const SegmentationScore& o) {
  objects += o.objects, segments += o.segments, found += o.found, matched_segments += o.matched_segments;
  under_segmented += o.under_segmented, over_segmented += o.over_segmented, iou_sum += o.iou_sum;
  matches.clear(), segment_matched.clear(), segment_under.clear();
  return *this;
}

std::vector<uint32_t> ground_truth_labels(const sensor_msgs::msg::PointCloud2& cloud, const std::string& what) {
  validate_cloud(cloud, what);
  const sensor_msgs::msg::PointField* field = nullptr;
  for (const auto& f : cloud.fields)
    if (f.name == "label") field = &f;
  if (!field) throw CloudError(what + ": no 'label' field, so no ground truth to score against");
  using PF = sensor_msgs::msg::PointField;
  if (field->datatype != PF::UINT32 && field->datatype != PF::INT32 && field->datatype != PF::UINT16 &&
      field->datatype != PF::UINT8)
    throw CloudError(what + ": field 'label' has datatype " + std::to_string(field->datatype) +
                     ", not an unsigned or 32-bit integer");
  std::vector<uint32_t> labels(static_cast<size_t>(cloud.width) * cloud.height, 0);
  for (uint32_t r = 0; r < cloud.height; ++r)
    for (uint32_t c = 0; c < cloud.width; ++c) {
      const uint8_t* p = cloud.data.data() + static_cast<size_t>(r) * cloud.row_step +
                         static_cast<size_t>(c) * cloud.point_step + field->offset;
      uint32_t v = 0;
      if (field->datatype == PF::UINT8) v = *p;
      else if (field->datatype == PF::UINT16) { uint16_t s; std::memcpy(&s, p, 2); v = s; }
      else { int32_t s; std::memcpy(&s, p, 4); v = field->datatype == PF::INT32 && s < 0 ? 0 : static_cast<uint32_t>(s); }
      labels[static_cast<size_t>(r) * cloud.width + c] = v;
    }
  return labels;
}

SegmentationScore score_segmentation(const std::vector<uint32_t>& labels, const std::vector<pcl::Indices>& segments,
                                     const ScoreRules& rules) {
  std::map<uint32_t, size_t> object_points;
  for (const auto l : labels)
    if (l >= rules.min_object_label) ++object_points[l];
  for (auto it = object_points.begin(); it != object_points.end();)
    it = it->second < rules.min_object_points ? object_points.erase(it) : std::next(it);

  SegmentationScore s;
  s.objects = object_points.size();
  s.segments = segments.size();
  // overlap[k][label]: points of segment k on that object.
  std::vector<std::map<uint32_t, size_t>> overlap(segments.size());
  std::vector<bool> taken(labels.size(), false);
  for (size_t k = 0; k < segments.size(); ++k)
    for (const auto i : segments[k]) {
      if (i < 0 || static_cast<size_t>(i) >= labels.size())
        throw std::invalid_argument("segment " + std::to_string(k) + " has point " + std::to_string(i) +
                                    ", outside the " + std::to_string(labels.size()) + " labelled points");
      if (taken[static_cast<size_t>(i)])
        throw std::invalid_argument("point " + std::to_string(i) + " is in two segments (the second is " +
                                    std::to_string(k) + ")");
      taken[static_cast<size_t>(i)] = true;
      const auto g = object_points.find(labels[static_cast<size_t>(i)]);
      if (g != object_points.end()) ++overlap[k][g->first];
    }
  const auto covers = [&](size_t inter, size_t object_size) {
    return static_cast<double>(inter) > rules.cover_share * static_cast<double>(object_size);
  };

  s.segment_matched.assign(segments.size(), false);
  s.segment_under.assign(segments.size(), false);
  for (const auto& [label, size] : object_points) {
    ObjectMatch m{label, size, 0.0, -1};
    size_t pieces = 0;
    for (size_t k = 0; k < segments.size(); ++k) {
      const auto it = overlap[k].find(label);
      if (it == overlap[k].end()) continue;
      const size_t inter = it->second;
      const double iou = static_cast<double>(inter) / static_cast<double>(size + segments[k].size() - inter);
      if (iou > m.best_iou) m.best_iou = iou, m.best_segment = static_cast<int>(k);
      pieces += covers(inter, size);
    }
    if (m.best_iou >= rules.match_iou) {
      ++s.found;
      s.segment_matched[static_cast<size_t>(m.best_segment)] = true;
    }
    s.over_segmented += pieces >= 2;
    s.iou_sum += m.best_iou;
    s.matches.push_back(m);
  }
  for (size_t k = 0; k < segments.size(); ++k) {
    size_t covered = 0;
    for (const auto& [label, inter] : overlap[k]) covered += covers(inter, object_points[label]);
    s.segment_under[k] = covered >= 2;
    s.under_segmented += covered >= 2;
    s.matched_segments += s.segment_matched[k];
  }
  return s;
}

}  // namespace gpipm::perception
