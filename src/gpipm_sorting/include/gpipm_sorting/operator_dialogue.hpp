#pragma once
// What a person acting as the sorting executor is told and what they may answer (`gpipm sort --operator tty`).
// Free of DDS and of the message types, so the wording and the answer grammar can be tested on their own.
#include <cstdint>
#include <string>

namespace gpipm::sorting {

// The numbers are those of gpipm_interfaces::msg::SortingAction's kind constants.
enum class ActionKind : std::uint8_t { sort = 0, isolate = 1, look_again = 2, none = 3 };

// The fields of a SortingAction a person needs.
struct SortingActionView {
  std::uint64_t action_id = 0;
  std::uint32_t cycle = 0;
  ActionKind kind = ActionKind::none;
  std::uint32_t track_id = 0;
  std::string bin;                // destination bin (sort)
  double x = 0, y = 0, z = 0;     // target point, world frame, metres
};

// False for a kind number outside the four known ones (a newer or broken sender): nobody can be asked to do it.
bool is_known(ActionKind kind);

// One line for the person, e.g. "cycle 3, action 7: put the object at (0.12, -0.05) m (track 4) into the 'mug'
// bin". Positions are rounded to centimetres.
std::string describe_action(const SortingActionView& action);

struct Answer {
  enum class Kind { done, refused, skipped, quit, unrecognised };
  Kind kind = Kind::unrecognised;
  // refused: the person's reason, or "refused by the operator"; skipped: "skipped by the operator";
  // unrecognised: the line as typed (trimmed); empty otherwise.
  std::string reason;
  // refused with a correction: the category the person named ("n it is a cup", "label cup"); else empty.
  std::string label;
};

// One line typed by the person, case-insensitive, surrounding whitespace ignored:
//   "" / y / yes / done        -> done
//   n [REASON] / no [REASON]   -> refused (the reason keeps its original case)
//   n it is a CAT / n it's an CAT, l CAT / label CAT
//                              -> refused with label CAT (as typed), reason "it is a CAT": a correction
//   s / skip                   -> skipped (a refusal to the coordinator)
//   q / quit                   -> quit
//   anything else              -> unrecognised (ask again with answer_help())
Answer parse_answer(const std::string& line);

// The ActionResult message for a done, refused or skipped answer, e.g. "refused by the operator: the bin is
// full", or "refused by the operator: it is a cup" for a correction. Throws std::invalid_argument for quit and
// unrecognised (they answer no action).
std::string result_message(const Answer& answer);
// The category a result message names as a correction, as result_message writes it ("refused by the operator:
// it is a cup" or "... it's an apple"); empty when it names none. What the coordinator reads from an ActionResult.
std::string parse_correction(const std::string& result_message);
// True only for done.
bool result_success(const Answer& answer);

// The prompt after each instruction (no newline): "done?" when the person does the action, "let the arm do it?"
// when an accepted action goes on to an arm. And the line shown after an unrecognised answer.
std::string answer_prompt(bool arm_executes = false);
std::string answer_help(bool arm_executes = false);

}  // namespace gpipm::sorting
