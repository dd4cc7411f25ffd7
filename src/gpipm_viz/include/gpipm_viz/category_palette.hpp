#pragma once
// The fixed colours of object categories in every gpipm picture, so that a mug is the same orange in every cycle,
// run and report. The table is in src/gpipm_viz/README.md.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace gpipm::viz {

struct Rgb {
  std::uint8_t r, g, b;
};

inline bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
inline bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }

// The simulator's built-in categories (gpipm::sim::model_categories()) have their own fixed, clearly distinct,
// saturated colours. Any other name gets one of a second fixed list, chosen by a hash of the name that is the
// same on every machine and run (FNV-1a, not std::hash).
Rgb category_colour(const std::string& category);

// The colour of objects whose confidence is below the caller's threshold: a light grey, brighter than any
// dimmed background point (those are at most 40% of full brightness), so uncertain objects still stand out.
Rgb uncertain_colour();

// The built-in categories and their colours, in the simulator's order.
const std::vector<std::pair<std::string, Rgb>>& documented_palette();

// The second list, for names outside documented_palette().
const std::vector<Rgb>& fallback_palette();

// "#rrggbb", lower case.
std::string to_hex(const Rgb& colour);

}  // namespace gpipm::viz
