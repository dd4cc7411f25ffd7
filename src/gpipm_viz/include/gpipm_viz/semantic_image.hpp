#pragma once
// A picture of a coloured cloud for people: each object labelled "category confidence", a legend of the
// categories present and a title line.
#include <opencv2/core.hpp>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

#include "gpipm_viz/semantic_cloud.hpp"

namespace gpipm::viz {

// `coloured` is normally colour_by_category()'s result and `objects` the objects it was coloured with.
// Organised cloud (height > 1): one pixel per point, NaN points black; an object's label sits at the pixel of its
// point nearest its centroid. Unorganised cloud: a top-down orthographic view 640 pixels wide, looking down the
// frame's z axis (clouds in the world frame, z up), x to the right, y up, higher points drawn over lower ones;
// the label sits at the centroid's projection. Labels are white with a dark outline; the title is the top line;
// the legend (bottom left) lists the categories of the confident objects and, when some object's confidence is
// below `uncertain_below`, an "uncertain" entry in uncertain_colour(). BGR, 8 bits.
// Throws std::out_of_range naming the object and the index when an index is outside the cloud.
cv::Mat render_semantic_image(const pcl::PointCloud<pcl::PointXYZRGBA>& coloured,
                              const std::vector<LabelledObject>& objects, const std::string& title,
                              double uncertain_below = 0.0);

}  // namespace gpipm::viz
