#pragma once
// A Kinect-class depth noise model, each effect switchable:
//  - axial noise: Gaussian with sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 metres (Nguyen, Izadi, Lovell 2012, for
//    surfaces facing the sensor; it grows towards grazing angles, which are dropped below);
//  - lateral noise: each pixel takes its depth from a neighbour displaced by a Gaussian of ~0.8 px;
//  - quantisation of disparity to 1/8 pixel with a 7.5 cm baseline and 580 px focal length, so the depth step
//    is z^2 / (8 * 580 * 0.075) ~ 2.9 mm at 1 m;
//  - missing depth where the surface is seen at more than ~78 degrees from its normal, and near depth
//    discontinuities (object edges).
#include <cstdint>
#include <vector>

#include "gpipm_sim/random.hpp"

namespace gpipm::sim {

struct DepthNoiseOptions {
  bool enabled = true;  // false: the exact rendered depth
  bool axial = true;
  bool lateral = true;
  bool quantisation = true;
  bool grazing_dropout = true;
  bool edge_dropout = true;

  double axial_sigma_at_0_4 = 0.0012;   // metres
  double axial_sigma_quadratic = 0.0019;  // metres per (metre - 0.4)^2
  double lateral_sigma_pixels = 0.8;
  double disparity_baseline = 0.075;    // metres
  double disparity_focal = 580.0;       // pixels
  double disparity_subpixel = 0.125;    // pixels
  double max_incidence_degrees = 78.0;
  // A neighbour within edge_radius pixels that is missing or differs by more than edge_jump (metres, plus
  // edge_jump_relative times the depth) makes the pixel an edge pixel, dropped with this probability.
  int edge_radius = 1;
  double edge_jump = 0.01;
  double edge_jump_relative = 0.02;
  double edge_dropout_probability = 0.6;
};

// The model's standard deviation of axial noise at depth z.
double axial_sigma(const DepthNoiseOptions& options, double z);
// Depth after disparity quantisation.
double quantise_depth(const DepthNoiseOptions& options, double z);

// Applies the model to a clean depth image (metres, NaN = missing) in place. `cos_incidence` holds |cos| of the
// angle between surface normal and viewing ray per pixel (same size; may be empty to skip grazing dropout).
void apply_depth_noise(const DepthNoiseOptions& options, int width, int height, std::vector<float>& depth,
                       const std::vector<float>& cos_incidence, Random& random);

}  // namespace gpipm::sim
