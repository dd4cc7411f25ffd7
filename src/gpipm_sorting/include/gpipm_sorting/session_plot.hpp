#pragma once
// A sorting session as one picture, across its whole width whatever the number of cycles: per cycle, the
// confidence of every track on the table (dots, the one acted on ringed) against the threshold; under it the
// action's kind (sort, isolate, look again, none) and its outcome (right bin, wrong bin, set aside, refused,
// corrected by the operator) as coloured glyphs; below, one text row per cycle saying on which track and object,
// into which bin, how it went and the policy's why (cycle_summary.hpp). The title has the score, the actions per
// object and the isolations and looks. Long sessions grow the picture's height, not its width.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gpipm_sorting/cycle_summary.hpp"
#include "gpipm_sorting/sorting_session.hpp"

namespace gpipm::sorting {

// `acted_confidence`, when not empty, is per cycle the confidence of the track acted on (NaN: not known); it is
// ringed among the dots. Throws std::invalid_argument naming the path when it is not one per cycle, and
// gpipm::viz::PngWriteError naming the path when the file cannot be written.
void write_session_png(const SessionResult& session, const std::string& path, double confidence_threshold,
                       const std::vector<double>& acted_confidence = {});

// The colours (blue, green, red, as OpenCV orders them) the picture and its legend give each action's kind and
// each outcome.
std::array<std::uint8_t, 3> kind_colour(Decision::Kind kind);
std::array<std::uint8_t, 3> outcome_colour(CycleOutcome outcome);

}  // namespace gpipm::sorting
