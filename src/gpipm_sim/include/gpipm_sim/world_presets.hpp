#pragma once
// Named evaluation worlds: how objects are placed (benign or cluttered) and whether YCB scans are mixed in.
#include <string>
#include <vector>

#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/world_generator.hpp"

namespace gpipm::sim {

// "benign", "cluttered", "ycb", "cluttered_ycb".
std::vector<std::string> world_preset_names();

// The generator options of a preset, every object placed for `view` (the evaluation camera by default: 0.9 m,
// 50 degrees, azimuth 0 over the default table):
//   benign: the evaluation worlds of before the presets (close_fraction default, every object whole in view);
//   cluttered: many touching objects, some behind others, some only partly in view; parametric shapes;
//   ycb: benign placement, half the objects YCB scans (of the categories ycb_directory/categories.csv lists);
//   cluttered_ycb: both.
// Throws std::invalid_argument for an unknown name (listing the names) or a YCB preset without ycb_directory.
WorldGeneratorOptions world_preset(const std::string& name, const std::string& ycb_directory = "",
                                   const CameraView& view = default_camera_view(Table{}));

// One line for a report: "close 0.30 (1-10 mm), behind 0.00, partly visible 0.00 (>= 40 %), ...".
std::string describe_world_options(const WorldGeneratorOptions& options);

}  // namespace gpipm::sim
