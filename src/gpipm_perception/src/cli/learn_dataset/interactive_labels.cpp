#include "interactive_labels.hpp"

#include <cstdio>
#include <filesystem>

#include "gpipm_perception/segmentation_image.hpp"
#include "gpipm_viz/png_file.hpp"
#include "object_labels.hpp"

namespace gpipm::perception::dataset {

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

void describe(std::size_t i, const SegmentedObject& o) {
  const Eigen::Vector3f& c = o.centroid;
  const Eigen::Vector3f size = o.box.extents * 100.0f;
  std::fprintf(stderr, "  object %zu: centroid (%.3f, %.3f, %.3f) m, %.1f x %.1f x %.1f cm, %zu points\n", i, c.x(), c.y(),
               c.z(), size.x(), size.y(), size.z(), o.indices.size());
}

}  // namespace

Answers ask_labels(const Capture& capture, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                   const TableSegmentation& segmentation, const std::string& picture_dir, std::istream& in) {
  const std::string picture = (std::filesystem::path(picture_dir) / (capture.id + "_segmentation.png")).string();
  gpipm::viz::write_png(render_segmentation(cloud, segmentation), picture);
  std::fprintf(stderr, "%s: %zu objects, numbered in %s\n", capture.where.c_str(), segmentation.objects.size(),
               picture.c_str());
  for (std::size_t i = 0; i < segmentation.objects.size(); ++i) describe(i + 1, segmentation.objects[i]);
  Answers answers;
  answers.labels.resize(segmentation.objects.size());
  for (std::size_t i = 0; i < segmentation.objects.size();) {
    std::fprintf(stderr, "  object %zu: category (empty or s: skip, q: stop)? ", i + 1);
    std::string line;
    if (!std::getline(in, line) || trimmed(line) == "q") {
      answers.stop = true;
      std::fprintf(stderr, "\n");
      return answers;
    }
    const std::string answer = trimmed(line);
    if (answer.empty() || answer == "s") {
      ++i;
    } else if (const std::string problem = label_problem(answer); !problem.empty()) {
      std::fprintf(stderr, "  %s\n", problem.c_str());
    } else {
      answers.labels[i++] = answer;
    }
  }
  return answers;
}

}  // namespace gpipm::perception::dataset
