#include "gpipm_viz/semantic_cloud.hpp"

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <stdexcept>

#include "gpipm_viz/category_palette.hpp"
#include "index_check.hpp"
#include "write_failure.hpp"

namespace gpipm::viz {

namespace {

// Background at 40% of its brightness: dark enough that every palette colour and the uncertain grey stand out,
// light enough that the table and the scene stay recognisable.
constexpr float kBackgroundGain = 0.4f;

void paint(pcl::PointXYZRGBA& p, const Rgb& c) { p.r = c.r, p.g = c.g, p.b = c.b; }

void dim(pcl::PointXYZRGBA& p) {
  // Rec. 601 luma: the grey a person sees as equally bright.
  const float luma = 0.299f * p.r + 0.587f * p.g + 0.114f * p.b;
  const auto grey = static_cast<std::uint8_t>(std::lround(kBackgroundGain * luma));
  p.r = p.g = p.b = grey;
}

}  // namespace

bool is_uncertain(const LabelledObject& object, double uncertain_below) {
  return !(object.confidence >= uncertain_below);
}

pcl::PointCloud<pcl::PointXYZRGBA> colour_by_category(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                                      const std::vector<LabelledObject>& objects,
                                                      double uncertain_below) {
  if (std::isnan(uncertain_below))
    throw std::invalid_argument("colour_by_category: the uncertainty threshold uncertain_below is NaN");
  detail::check_indices(objects, cloud.size(), "colour_by_category");
  pcl::PointCloud<pcl::PointXYZRGBA> coloured = cloud;  // keeps width, height, header, sensor pose, is_dense
  for (auto& p : coloured.points) dim(p);
  for (const auto& o : objects) {
    const Rgb colour = is_uncertain(o, uncertain_below) ? uncertain_colour() : category_colour(o.category);
    for (const int i : o.indices) paint(coloured[static_cast<std::size_t>(i)], colour);
  }
  return coloured;
}

void write_semantic_pcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBA>& coloured) {
  int result = -1;
  try {
    result = pcl::io::savePCDFileBinaryCompressed(path, coloured);  // LZF: the NaN pixels of an organised cloud cost little
  } catch (const pcl::PCLException& e) {
    throw std::runtime_error(detail::write_failure("PCD file", path, e.detailedMessage()));
  }
  if (result != 0) throw std::runtime_error(detail::write_failure("PCD file", path, "PCL's writer failed"));
}

}  // namespace gpipm::viz
