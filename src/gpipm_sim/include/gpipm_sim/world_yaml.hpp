#pragma once
// A world as a small YAML file, so that a scene can be named, kept and reproduced:
//
//   name: demo
//   seed: 7
//   table: {size: [1.2, 0.8], height: 0.75, thickness: 0.03, colour: [150, 110, 75]}
//   objects:
//     - id: 1
//       category: mug
//       parameters: {radius: 0.04, height: 0.095}   # optional, defaults otherwise
//       colour: [40, 60, 150]                         # optional, the palette's first otherwise
//       mesh: /path/to/025_mug.ply                    # optional: a mesh file instead of the parametric model
//                                                     # (a relative path is relative to the world file)
//       position: [0.1, -0.05]                        # x y (resting height computed) or x y z
//       orientation: [1, 0, 0, 0]                     # quaternion w x y z; or
//       stable_pose: 0                                # index into stable_poses(), with
//       yaw: 30                                       # degrees about the vertical
//   removed:                                          # written by the operator
//     - {bin: cans, object: {...same keys...}}
#include <stdexcept>
#include <string>

#include "gpipm_sim/world.hpp"

namespace gpipm::sim {

// "<file>:<line>: <what>" for anything that cannot be read or is physically impossible (overlaps, floating
// objects, unknown categories, bad parameters).
class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The objects come back prepared and checked with check_world. Relative mesh paths are taken relative to
// `base_directory` (load_world: the world file's folder; empty: the working directory).
World parse_world(const std::string& yaml_text, const std::string& source_name = "<string>",
                  const std::string& base_directory = "");
World load_world(const std::string& path);

// Full precision: load(save(w)) reproduces poses and parameters exactly.
std::string world_to_yaml(const World& world);
void save_world(const World& world, const std::string& path);

}  // namespace gpipm::sim
