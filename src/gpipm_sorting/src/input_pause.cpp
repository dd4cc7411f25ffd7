#include "gpipm_sorting/input_pause.hpp"

namespace gpipm::sorting {

InputPause::Event InputPause::update(const std::string& missing, Clock::time_point now, bool starting) {
  if (!missing.empty()) {
    back_since_.reset();
    if (!paused_ || missing != missing_) {
      // Peers of one host are declared lost one by one, as each lease runs out: said again when the list changes.
      if (!paused_) paused_since_ = now;
      paused_ = true;
      missing_ = missing;
      return Event::paused;
    }
    return now - paused_since_ > max_pause_ ? Event::gave_up : Event::none;
  }
  if (!paused_) return Event::none;
  if (!starting && !back_since_) {
    back_since_ = now;
    return Event::back;
  }
  if (!starting && now - *back_since_ < grace_) return Event::none;
  paused_ = false;
  back_since_.reset();
  pause_length_ = now - paused_since_;
  return Event::resumed;
}

}  // namespace gpipm::sorting
