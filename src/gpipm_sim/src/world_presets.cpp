#include "gpipm_sim/world_presets.hpp"

#include <cstdio>
#include <stdexcept>

namespace gpipm::sim {

namespace {

// Chosen so that a real share of objects touch or hide each other: over 50 evaluation worlds of 4-10 objects
// (gpipm_sim_clutter_figures 50 99) 72 % have a neighbour within 1 cm (benign: 47 %), 28 % are less than 90 %
// unoccluded (11 %) and 15 % are not wholly in the image (0 %). behind_fraction takes precedence over
// close_fraction, so about 0.7 x 0.65 = 45 % of the objects after the first are placed against another.
void add_clutter(WorldGeneratorOptions& o) {
  o.close_fraction = 0.7;
  o.behind_fraction = 0.35;
  o.partly_visible_share = 0.2;
  o.min_visible_fraction = 0.4;
}

void add_ycb(WorldGeneratorOptions& o, const std::string& name, const std::string& ycb_directory) {
  if (ycb_directory.empty()) {
    throw std::invalid_argument("world preset '" + name +
                                "' needs the YCB directory (e.g. $GPIPM_DATA/models/ycb), got none");
  }
  o.ycb_share = 0.5;
  o.ycb_directory = ycb_directory;
}

std::string joined_names() {
  std::string all;
  for (const auto& n : world_preset_names()) all += (all.empty() ? "" : ", ") + n;
  return all;
}

}  // namespace

std::vector<std::string> world_preset_names() { return {"benign", "cluttered", "ycb", "cluttered_ycb"}; }

WorldGeneratorOptions world_preset(const std::string& name, const std::string& ycb_directory,
                                   const CameraView& view) {
  WorldGeneratorOptions o;
  o.view = view;
  if (name == "benign") return o;
  if (name == "cluttered" || name == "cluttered_ycb") add_clutter(o);
  if (name == "ycb" || name == "cluttered_ycb") add_ycb(o, name, ycb_directory);
  if (name == "cluttered" || name == "ycb" || name == "cluttered_ycb") return o;
  throw std::invalid_argument("unknown world preset '" + name + "' (known: " + joined_names() + ")");
}

std::string describe_world_options(const WorldGeneratorOptions& o) {
  char line[512];
  std::snprintf(line, sizeof line,
                "table %.2f x %.2f m, close %.2f (%.0f-%.0f mm), behind %.2f (%.0f-%.0f mm), partly visible %.2f "
                "(>= %.0f %% of the hull in view), upright %.2f, ycb %.2f, %s",
                o.table.size.x(), o.table.size.y(), o.close_fraction, 1e3 * o.close_gap_min, 1e3 * o.close_gap_max,
                o.behind_fraction, 1e3 * o.behind_gap_min, 1e3 * o.behind_gap_max, o.partly_visible_share,
                100 * o.min_visible_fraction, o.upright_share, o.ycb_share,
                o.view ? "placed for the camera's view" : "placed anywhere on the table");
  return line;
}

}  // namespace gpipm::sim
