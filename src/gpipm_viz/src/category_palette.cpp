#include "gpipm_viz/category_palette.hpp"

#include <cstdio>

namespace gpipm::viz {

const std::vector<std::pair<std::string, Rgb>>& documented_palette() {
  // Saturated hues spread around the wheel, light and dark ones alternating where hues are close (cyan/teal,
  // yellow/lime), so that neighbours on a table stay apart. None is grey: grey means "uncertain" or background.
  static const std::vector<std::pair<std::string, Rgb>> palette = {
      {"can", {214, 40, 57}},      // red
      {"bottle", {46, 111, 216}},  // blue
      {"mug", {240, 138, 36}},     // orange
      {"cup", {53, 168, 82}},      // green
      {"bowl", {142, 79, 203}},    // purple
      {"plate", {25, 184, 201}},   // cyan
      {"box", {143, 90, 50}},      // brown
      {"ball", {236, 106, 176}},   // pink
      {"banana", {242, 210, 27}},  // yellow
      {"carton", {16, 112, 106}},  // dark teal
      {"fruit", {164, 207, 46}},   // lime
  };
  return palette;
}

const std::vector<Rgb>& fallback_palette() {
  static const std::vector<Rgb> palette = {
      {178, 45, 110},   // raspberry
      {92, 122, 31},    // olive
      {59, 63, 168},    // indigo
      {201, 162, 39},   // ochre
      {42, 157, 143},   // sea green
      {122, 46, 27},    // maroon
      {111, 168, 220},  // sky blue
      {217, 140, 224},  // lilac
  };
  return palette;
}

Rgb uncertain_colour() { return {180, 180, 180}; }

Rgb category_colour(const std::string& category) {
  for (const auto& [name, colour] : documented_palette())
    if (name == category) return colour;
  // 32-bit FNV-1a: defined byte by byte, so the colour of a name never changes between builds or machines.
  std::uint32_t hash = 2166136261u;
  for (const char c : category) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 16777619u;
  }
  const auto& fallback = fallback_palette();
  return fallback[hash % fallback.size()];
}

std::string to_hex(const Rgb& colour) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", colour.r, colour.g, colour.b);
  return text;
}

}  // namespace gpipm::viz
