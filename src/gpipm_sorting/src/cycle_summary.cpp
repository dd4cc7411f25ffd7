#include "gpipm_sorting/cycle_summary.hpp"

#include "gpipm_learning/open_set.hpp"

namespace gpipm::sorting {

namespace {

const char* kind_verb(Decision::Kind kind) {
  switch (kind) {
    case Decision::Kind::sort: return "sort";
    case Decision::Kind::isolate: return "isolate";
    case Decision::Kind::look: return "look again at";
    case Decision::Kind::none: break;
  }
  return "no action";
}

// "track 4 (object 7, mug)": what the policy chose and what the operator found there.
std::string subject(const CycleRecord& c) {
  std::string s = "track " + std::to_string(c.decision.track_id);
  std::string found = c.object_id ? "object " + std::to_string(c.object_id) : "";
  if (!c.true_category.empty()) found += (found.empty() ? "" : ", ") + c.true_category;
  return found.empty() ? s : s + " (" + found + ")";
}

// The recorded outcome without a leading "refused: ", which the outcome's name already says.
std::string refusal(const CycleRecord& c) {
  const std::string prefix = "refused: ";
  const std::string why = c.outcome.rfind(prefix, 0) == 0 ? c.outcome.substr(prefix.size()) : c.outcome;
  return why.empty() ? "refused" : "refused: " + why;
}

const char* done_text(Decision::Kind kind) {
  if (kind == Decision::Kind::sort) return "sorted (its category was not recorded)";
  return kind == Decision::Kind::isolate ? "isolated" : "seen again";
}

std::string outcome_text(const CycleRecord& c) {
  switch (cycle_outcome(c)) {
    case CycleOutcome::right_bin: return "right bin";
    case CycleOutcome::wrong_bin: return "wrong bin";
    case CycleOutcome::set_aside: return "set aside as unknown";
    case CycleOutcome::refused: return refusal(c);
    case CycleOutcome::corrected: return "corrected by the operator: it is a " + c.corrected_to;
    case CycleOutcome::done: return done_text(c.decision.kind);
    case CycleOutcome::none: break;
  }
  return c.outcome;
}

}  // namespace

std::string outcome_name(const CycleRecord& c) {
  switch (cycle_outcome(c)) {
    case CycleOutcome::right_bin: return "right bin";
    case CycleOutcome::wrong_bin: return "wrong bin";
    case CycleOutcome::set_aside: return "set aside";
    case CycleOutcome::refused: return "refused";
    case CycleOutcome::corrected: return "corrected";
    case CycleOutcome::done: return c.decision.kind == Decision::Kind::sort ? "sorted" : done_text(c.decision.kind);
    case CycleOutcome::none: break;
  }
  return "";
}

CycleOutcome cycle_outcome(const CycleRecord& c) {
  if (c.decision.kind == Decision::Kind::none) return CycleOutcome::none;
  if (!c.corrected_to.empty()) return CycleOutcome::corrected;
  if (!c.executed) return CycleOutcome::refused;
  if (c.decision.kind != Decision::Kind::sort || c.true_category.empty()) return CycleOutcome::done;
  if (c.correct) return CycleOutcome::right_bin;
  return c.bin == gpipm::learning::kUnknownClass ? CycleOutcome::set_aside : CycleOutcome::wrong_bin;
}

std::string cycle_what(const CycleRecord& c) {
  if (c.decision.kind == Decision::Kind::none)
    return std::string(kind_verb(c.decision.kind)) + ": " + (c.decision.reason.empty() ? c.outcome : c.decision.reason);
  std::string what = std::string(kind_verb(c.decision.kind)) + " " + subject(c);
  if (c.decision.kind == Decision::Kind::sort && !c.bin.empty())
    what += " into the " + c.bin + " bin" + (c.operator_label ? " (the operator's label)" : "");
  return what + ": " + outcome_text(c);
}

std::string cycle_why(const CycleRecord& c) {
  return c.decision.kind == Decision::Kind::none ? "" : c.decision.reason;
}

std::string cycle_line(const CycleRecord& c) {
  const std::string why = cycle_why(c);
  return cycle_what(c) + (why.empty() ? "" : "  | why: " + why);
}

ActionCounts count_actions(const SessionResult& s) {
  ActionCounts n;
  for (const CycleRecord& c : s.cycles) {
    if (c.decision.kind == Decision::Kind::sort) ++n.sorts;
    if (c.decision.kind == Decision::Kind::isolate) ++n.isolations;
    if (c.decision.kind == Decision::Kind::look) ++n.looks;
    const CycleOutcome o = cycle_outcome(c);
    if (o == CycleOutcome::refused) ++n.refused;
    if (o == CycleOutcome::corrected) ++n.corrected;
  }
  return n;
}

}  // namespace gpipm::sorting
