#pragma once
// Objects of an organized cloud (one point per pixel of a depth camera), segmented in image space: the pixels above
// the table are joined to their 4-neighbours unless the surface breaks between them, and every connected region is
// one object. The surface breaks where
//   - the depth jumps (one object in front of another, or of the table behind it);
//   - it creases concavely by more than a tolerance (a box standing on or beside another, a handle on a body): the
//     pixel's point lies behind the chord between the points a fixed distance (in metres) before and after it,
//     the test LCCP makes between supervoxels, here along every row and column at two scales;
//   - it folds back on itself (a cup's or a bowl's rim, between the outside and the inside).
// Pixels on a break belong to no region at first; they then join the region they touch through continuous depth.
// Why image space: a 640x480 scene needs no search structure, each stage is one pass over the pixels.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <cstdint>
#include <vector>

namespace gpipm::perception {

// Defaults measured on the 51 mOSD scenes (Kinect, 0.6-1.5 m) with bench/perception/clutter_run.sh.
struct SurfaceEdgeParameters {
  int smoothing_pixels = 1;            // half-width of the box the points are averaged over (3x3: keeps thin faces)
  float depth_jump = 0.02f;            // neighbours further apart than this times their depth are not joined
  float edge_baseline = 0.008f;        // metres a crease is measured over (and three times this, for wide ones)
  float concavity_tolerance_degrees = 20.0f;  // a concave crease bending more than this separates
  float min_crease_depth = 0.0f;       // metres a crease must be deep (behind its chord) to separate
  float fold_angle_degrees = 120.0f;   // normals turning more than this across the baseline separate (a rim)
  int min_region_pixels = 300;         // a smaller region is not an object of its own; its pixels join a neighbour
};

// `candidate` marks the pixels to segment (one byte per point, non-zero = above the table and in the workspace);
// their points must be finite. Returns the regions as indices into the cloud, each sorted; every candidate pixel is
// in at most one. Throws std::invalid_argument when the cloud is not organized or the mask has the wrong size.
std::vector<pcl::Indices> segment_surface_edges(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                                const std::vector<uint8_t>& candidate,
                                                const SurfaceEdgeParameters& parameters);

// The depth camera's focal length in pixels, from how x/z and y/z step between neighbouring pixels (median of
// the steps); 0 when the cloud gives too few neighbours to tell.
float focal_length_pixels(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud);

}  // namespace gpipm::perception
