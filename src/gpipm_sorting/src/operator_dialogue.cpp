#include "gpipm_sorting/operator_dialogue.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gpipm::sorting {

namespace {

std::string trimmed(const std::string& s) {
  std::size_t begin = 0, end = s.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(s[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(s[end - 1]))) --end;
  return s.substr(begin, end - begin);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Centimetres, without "-0.00" for a coordinate that rounds to zero.
std::string metres(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  if (std::fabs(v) < 0.005) v = 0.0;
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

const char* const kRefused = "refused by the operator";

// CAT of "it is a CAT", "it's an CAT" (case-insensitive words, CAT as typed); empty otherwise.
std::string named_category(const std::string& text) {
  const std::string t = lower(text);
  for (const char* head : {"it is a ", "it is an ", "it's a ", "it's an ", "its a ", "its an "}) {
    const std::string h = head;
    if (t.rfind(h, 0) == 0) return trimmed(text.substr(h.size()));
  }
  return "";
}

Answer correction(const std::string& category) { return {Answer::Kind::refused, "it is a " + category, category}; }

}  // namespace

bool is_known(ActionKind kind) {
  switch (kind) {
    case ActionKind::sort:
    case ActionKind::isolate:
    case ActionKind::look_again:
    case ActionKind::none:
      return true;
  }
  return false;
}

std::string describe_action(const SortingActionView& a) {
  const std::string head = "cycle " + std::to_string(a.cycle) + ", action " + std::to_string(a.action_id) + ": ";
  const std::string object =
      "the object at (" + metres(a.x) + ", " + metres(a.y) + ") m (track " + std::to_string(a.track_id) + ")";
  switch (a.kind) {
    case ActionKind::sort:
      return head + "put " + object + " into the '" + a.bin + "' bin";
    case ActionKind::isolate:
      return head + "move " + object + " away from the others";
    case ActionKind::look_again:
      return head + "nothing to move, the camera looks again";
    case ActionKind::none:
      return head + "nothing to do";
  }
  return head + "unknown action kind " + std::to_string(static_cast<unsigned>(a.kind));
}

Answer parse_answer(const std::string& line) {
  const std::string text = trimmed(line);
  const std::string word = lower(text.substr(0, text.find_first_of(" \t")));
  const std::string rest = word.size() < text.size() ? trimmed(text.substr(word.size())) : "";
  if (word.empty() || ((word == "y" || word == "yes" || word == "done") && rest.empty()))
    return {Answer::Kind::done, "", ""};
  if (word == "n" || word == "no") {
    const std::string category = named_category(rest);
    if (!category.empty()) return correction(category);
    return {Answer::Kind::refused, rest.empty() ? kRefused : rest, ""};
  }
  if ((word == "l" || word == "label") && !rest.empty()) return correction(rest);
  if ((word == "s" || word == "skip") && rest.empty()) return {Answer::Kind::skipped, "skipped by the operator", ""};
  if ((word == "q" || word == "quit") && rest.empty()) return {Answer::Kind::quit, "", ""};
  return {Answer::Kind::unrecognised, text, ""};
}

std::string result_message(const Answer& answer) {
  switch (answer.kind) {
    case Answer::Kind::done:
      return "done by the operator";
    case Answer::Kind::refused:
      return answer.reason == kRefused ? answer.reason : std::string(kRefused) + ": " + answer.reason;
    case Answer::Kind::skipped:
      return answer.reason;
    case Answer::Kind::quit:
    case Answer::Kind::unrecognised:
      break;
  }
  throw std::invalid_argument("result_message: the answer '" + answer.reason + "' does not answer an action");
}

std::string parse_correction(const std::string& message) {
  const std::string head = std::string(kRefused) + ": ";
  if (message.rfind(head, 0) != 0) return "";
  return named_category(trimmed(message.substr(head.size())));
}

bool result_success(const Answer& answer) { return answer.kind == Answer::Kind::done; }

std::string answer_prompt(bool arm_executes) {
  return arm_executes ? "let the arm do it? [Enter/y = yes, n REASON = no, l CAT = no, it is a CAT, s = skip, q = quit] "
                      : "done? [Enter/y = done, n REASON = cannot, l CAT = no, it is a CAT, s = skip, q = quit] ";
}

std::string answer_help(bool arm_executes) {
  return arm_executes ? "answer y (or just Enter) to let the arm do it, n and a reason to refuse, 'n it is a CAT' or "
                        "'l CAT' to refuse and say what the object is, s to skip it, q to stop being the operator"
                      : "answer y (or just Enter) once it is done, n and a reason if you cannot do it, 'n it is a CAT' "
                        "or 'l CAT' to refuse and say what the object is, s to skip it, q to stop being the operator";
}

}  // namespace gpipm::sorting
