#include "gpipm_sorting/session_plot.hpp"

#include <opencv2/imgproc.hpp>

#include "gpipm_sorting/cycle_summary.hpp"
#include "gpipm_viz/png_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gpipm::sorting {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTextScale = 0.42;  // of the legend and the rows: readable at 100 %
const cv::Scalar kBlack(0, 0, 0), kGrey(110, 110, 110);

// A colour with a letter drawn on it (a glyph that survives black-and-white printing), and its legend.
struct Glyph {
  cv::Scalar colour;
  const char* letter;
  const char* name;
};

Glyph kind_glyph(Decision::Kind kind) {
  switch (kind) {
    case Decision::Kind::sort: return {{200, 120, 20}, "S", "sort"};
    case Decision::Kind::isolate: return {{20, 140, 245}, "I", "isolate"};
    case Decision::Kind::look: return {{150, 150, 0}, "L", "look again"};
    case Decision::Kind::none: break;
  }
  return {{205, 205, 205}, "-", "none"};
}

Glyph outcome_glyph(CycleOutcome outcome) {
  switch (outcome) {
    case CycleOutcome::right_bin: return {{60, 170, 60}, "+", "right bin"};
    case CycleOutcome::wrong_bin: return {{40, 40, 220}, "x", "wrong bin"};
    case CycleOutcome::set_aside: return {{0, 200, 230}, "?", "set aside as unknown"};
    case CycleOutcome::refused: return {{70, 70, 70}, "R", "refused"};
    case CycleOutcome::corrected: return {{200, 40, 200}, "C", "corrected by the operator"};
    case CycleOutcome::done: return {{240, 210, 175}, ".", "done (not judged)"};
    case CycleOutcome::none: break;
  }
  return {{235, 235, 235}, "", "no action"};
}

std::array<std::uint8_t, 3> bgr(const cv::Scalar& c) {
  return {static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]), static_cast<std::uint8_t>(c[2])};
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour = kBlack) {
  cv::putText(img, s, at, kFont, scale, colour, 1, cv::LINE_AA);
}

int text_width(const std::string& s, double scale) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, 1, &baseline).width;
}

// Cut to `max_width` pixels with "..." rather than run off the picture.
std::string elided(std::string s, double scale, int max_width) {
  if (text_width(s, scale) <= max_width) return s;
  while (!s.empty() && text_width(s + "...", scale) > max_width) s.pop_back();
  return s + "...";
}

// The glyph in `cell`: `label` when it fits, else the letter (none in a narrow cell), black on a light colour and
// white on a dark one.
void draw_glyph(cv::Mat& img, const cv::Rect& cell, const Glyph& g, const std::string& label = "") {
  cv::rectangle(img, cell, g.colour, cv::FILLED);
  const std::string shown = !label.empty() && text_width(label, 0.4) + 4 <= cell.width ? label : g.letter;
  if (cell.width < 10 || shown.empty()) return;
  const double luma = 0.114 * g.colour[0] + 0.587 * g.colour[1] + 0.299 * g.colour[2];
  const int w = text_width(shown, 0.4);
  text(img, shown, {cell.x + (cell.width - w) / 2, cell.y + cell.height / 2 + 5}, 0.4,
       luma > 150 ? kBlack : cv::Scalar(255, 255, 255));
}

// Where everything goes: the plot spans the width whatever the number of cycles, the text rows grow the height.
struct Layout {
  int width = 1100, left = 56, right = 72, plot_top = 124, plot_h = 240, strip_h = 20, row_h = 18;
  int cycles = 0;
  double step = 0;     // pixels per cycle
  int text_lines = 0;  // of the rows below, one or two per cycle

  explicit Layout(int n) : cycles(n), step(static_cast<double>(plot_w()) / std::max(1, n)) {}
  int plot_w() const { return width - left - right; }
  int plot_bottom() const { return plot_top + plot_h; }
  int strip_top(int strip) const { return plot_bottom() + 4 + strip * (strip_h + 2); }
  int labels_y() const { return strip_top(2) + 14; }
  int rows_top() const { return labels_y() + 12; }
  int height() const { return rows_top() + row_h * (text_lines + 1) + 8; }
  int text_x() const { return left + 44; }
  int text_w() const { return width - 12 - text_x(); }
  int cell_x(int i) const { return left + static_cast<int>(std::lround(step * i)); }
  int centre_x(int i) const { return left + static_cast<int>(std::lround(step * (i + 0.5))); }
  int y_of(double c) const { return plot_top + static_cast<int>(std::lround((1.0 - c) * plot_h)); }
};

std::string counted(int n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

void draw_title(cv::Mat& img, const SessionResult& s) {
  char line[320];
  std::snprintf(line, sizeof line, "%s on %s: %zu of %zu objects in the right bin, %zu wrong, %zu set aside, %zu left",
                s.policy.c_str(), s.world.c_str(), s.correct, s.objects, s.wrong, s.set_aside, s.left);
  text(img, elided(line, 0.6, img.cols - 24), {12, 26}, 0.6);
  const ActionCounts n = count_actions(s);
  char per_object[32] = "-";
  if (s.objects) std::snprintf(per_object, sizeof per_object, "%.2f", n.actions() / static_cast<double>(s.objects));
  std::snprintf(line, sizeof line,
                "actions per object %s: %s + %s + %s over %zu objects (of these, %d refused and %d corrected by "
                "the operator)",
                per_object, counted(n.sorts, "sort").c_str(), counted(n.isolations, "isolation").c_str(),
                counted(n.looks, "look").c_str(), s.objects, n.refused, n.corrected);
  text(img, elided(line, 0.48, img.cols - 24), {12, 50}, 0.48);
}

// One legend entry at `x` on the line whose glyphs stand on `y`; returns where the next one starts.
int legend_entry(cv::Mat& img, int x, int y, const Glyph& g) {
  draw_glyph(img, {x, y - 13, 16, 16}, g);
  text(img, g.name, {x + 20, y}, kTextScale);
  return x + 20 + text_width(g.name, kTextScale) + 16;
}

void draw_legend(cv::Mat& img) {
  int x = text_width("outcome:", kTextScale) + 20;
  text(img, "action:", {12, 76}, kTextScale);
  for (const auto k : {Decision::Kind::sort, Decision::Kind::isolate, Decision::Kind::look, Decision::Kind::none})
    x = legend_entry(img, x, 76, kind_glyph(k));
  cv::circle(img, {x + 6, 71}, 3, kGrey, cv::FILLED, cv::LINE_AA);
  text(img, "confidence of each track on the table,", {x + 16, 76}, kTextScale);
  x += 16 + text_width("confidence of each track on the table,", kTextScale) + 10;
  cv::circle(img, {x + 6, 71}, 6, kind_glyph(Decision::Kind::sort).colour, 2, cv::LINE_AA);
  text(img, "ringed in its action's colour: the track acted on", {x + 18, 76}, kTextScale);
  x = text_width("outcome:", kTextScale) + 20;
  text(img, "outcome:", {12, 98}, kTextScale);
  for (const auto o : {CycleOutcome::right_bin, CycleOutcome::wrong_bin, CycleOutcome::set_aside,
                       CycleOutcome::refused, CycleOutcome::corrected, CycleOutcome::done})
    x = legend_entry(img, x, 98, outcome_glyph(o));
}

void draw_axes(cv::Mat& img, const Layout& l, double threshold) {
  cv::rectangle(img, {l.left, l.plot_top}, {l.left + l.plot_w(), l.plot_bottom()}, kBlack, 1);
  for (double c : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    cv::line(img, {l.left - 4, l.y_of(c)}, {l.left, l.y_of(c)}, kBlack);
    char label[8];
    std::snprintf(label, sizeof label, "%.2f", c);
    text(img, label, {12, l.y_of(c) + 4}, 0.4);
  }
  // Dashed, so that it is not taken for a track's line.
  const int y = l.y_of(threshold);
  for (int x = l.left; x < l.left + l.plot_w(); x += 9)
    cv::line(img, {x, y}, {std::min(x + 5, l.left + l.plot_w()), y}, kBlack, 1, cv::LINE_AA);
  // Right of the plot, where no dot can hide it.
  char label[16];
  std::snprintf(label, sizeof label, "%.2f", threshold);
  text(img, "threshold", {l.left + l.plot_w() + 6, y - 3}, 0.38);
  text(img, label, {l.left + l.plot_w() + 6, y + 13}, 0.38);
}

void draw_confidences(cv::Mat& img, const Layout& l, const SessionResult& s, const std::vector<double>& acted) {
  for (int i = 0; i < l.cycles; ++i) {
    const CycleRecord& c = s.cycles[static_cast<std::size_t>(i)];
    const int x = l.centre_x(i);
    for (double conf : c.confidences) cv::circle(img, {x, l.y_of(conf)}, 3, kGrey, cv::FILLED, cv::LINE_AA);
    if (acted.empty() || std::isnan(acted[static_cast<std::size_t>(i)])) continue;
    cv::circle(img, {x, l.y_of(acted[static_cast<std::size_t>(i)])}, 6, kind_glyph(c.decision.kind).colour, 2,
               cv::LINE_AA);
  }
}

// Under the plot, per cycle: the action's glyph, the outcome's, and every few cycles the cycle's number.
void draw_strips(cv::Mat& img, const Layout& l, const SessionResult& s) {
  text(img, "action", {4, l.strip_top(0) + 14}, 0.35);
  text(img, "outcome", {4, l.strip_top(1) + 14}, 0.35);
  const int every = std::max(1, static_cast<int>(std::ceil(30.0 / l.step)));
  for (int i = 0; i < l.cycles; ++i) {
    const CycleRecord& c = s.cycles[static_cast<std::size_t>(i)];
    const int x0 = l.cell_x(i) + 1, w = std::max(1, l.cell_x(i + 1) - l.cell_x(i) - 2);
    const Glyph kind = kind_glyph(c.decision.kind), outcome = outcome_glyph(cycle_outcome(c));
    const bool into = c.decision.kind == Decision::Kind::sort && !c.bin.empty();
    draw_glyph(img, {x0, l.strip_top(0), w, l.strip_h}, kind, into ? "sort into " + c.bin : kind.name);
    draw_glyph(img, {x0, l.strip_top(1), w, l.strip_h}, outcome, outcome_name(c));
    if (i % every != 0) continue;
    const std::string n = std::to_string(c.cycle);
    text(img, n, {l.centre_x(i) - text_width(n, 0.4) / 2, l.labels_y()}, 0.4);
  }
}

// A cycle's text: on one line when it fits, else what was done on the first and why on the second; elided.
std::vector<std::string> row_text(const CycleRecord& c, int max_width) {
  const std::string line = cycle_line(c), why = cycle_why(c);
  if (text_width(line, kTextScale) <= max_width) return {line};
  std::vector<std::string> lines = {elided(cycle_what(c), kTextScale, max_width)};
  if (!why.empty()) lines.push_back(elided("    why: " + why, kTextScale, max_width));
  return lines;
}

// Below: per cycle its number, glyphs, and what was done, on what, how it went and why; rows shaded in turn.
void draw_rows(cv::Mat& img, const Layout& l, const SessionResult& s,
               const std::vector<std::vector<std::string>>& rows) {
  int top = l.rows_top();
  text(img, "cycle", {8, top + l.row_h - 5}, kTextScale);
  text(img, "what the policy chose, on which track and object, how it went  | why it chose it",
       {l.text_x(), top + l.row_h - 5}, kTextScale);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CycleRecord& c = s.cycles[i];
    top += l.row_h * static_cast<int>(i == 0 ? 1 : rows[i - 1].size());
    const int lines = static_cast<int>(rows[i].size()), y = top + l.row_h - 5;
    if (i % 2 == 0) cv::rectangle(img, {0, top}, {l.width, top + l.row_h * lines - 1}, {244, 244, 244}, cv::FILLED);
    const std::string n = std::to_string(c.cycle);
    text(img, n, {l.left - 8 - text_width(n, kTextScale), y}, kTextScale);
    draw_glyph(img, {l.left, top + 1, 16, 16}, kind_glyph(c.decision.kind));
    draw_glyph(img, {l.left + 20, top + 1, 16, 16}, outcome_glyph(cycle_outcome(c)));
    const cv::Scalar ink = cycle_outcome(c) == CycleOutcome::wrong_bin ? cv::Scalar(30, 30, 190) : kBlack;
    for (int k = 0; k < lines; ++k)
      text(img, rows[i][static_cast<std::size_t>(k)], {l.text_x(), y + k * l.row_h}, kTextScale, ink);
  }
}

}  // namespace

std::array<std::uint8_t, 3> kind_colour(Decision::Kind kind) { return bgr(kind_glyph(kind).colour); }
std::array<std::uint8_t, 3> outcome_colour(CycleOutcome outcome) { return bgr(outcome_glyph(outcome).colour); }

void write_session_png(const SessionResult& s, const std::string& path, double threshold,
                       const std::vector<double>& acted_confidence) {
  if (!acted_confidence.empty() && acted_confidence.size() != s.cycles.size())
    throw std::invalid_argument("write_session_png(" + path + "): " + std::to_string(acted_confidence.size()) +
                                " confidences of the tracks acted on for " + std::to_string(s.cycles.size()) +
                                " cycles");
  Layout l(static_cast<int>(s.cycles.size()));
  std::vector<std::vector<std::string>> rows;
  for (const CycleRecord& c : s.cycles) {
    rows.push_back(row_text(c, l.text_w()));
    l.text_lines += static_cast<int>(rows.back().size());
  }
  cv::Mat img(l.height(), l.width, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_title(img, s);
  draw_legend(img);
  draw_axes(img, l, threshold);
  draw_confidences(img, l, s, acted_confidence);
  draw_strips(img, l, s);
  draw_rows(img, l, s, rows);
  gpipm::viz::write_png(img, path);  // throws naming the path and why
}

}  // namespace gpipm::sorting
