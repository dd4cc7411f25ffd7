#pragma once
// --interactive: a person names each segmented object of a capture. A picture of the segmentation (objects numbered
// from 1 as listed) is written, each object's number, centroid, size and points printed, and a category read per object
// from `in` (prompts on stderr, so stdout stays the command's report).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <istream>
#include <string>
#include <vector>

#include "capture_source.hpp"
#include "gpipm_perception/table_segmenter.hpp"

namespace gpipm::perception::dataset {

struct Answers {
  std::vector<std::string> labels;  // one per object, "" = skipped
  bool stop = false;                // q (or the end of the input): write what is labelled so far
};

// An empty line or "s" skips the object, "q" stops; anything else is the category (asked again when it cannot be
// one). The picture goes to PICTURE_DIR/<capture id>_segmentation.png.
Answers ask_labels(const Capture& capture, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                   const TableSegmentation& segmentation, const std::string& picture_dir, std::istream& in);

}  // namespace gpipm::perception::dataset
