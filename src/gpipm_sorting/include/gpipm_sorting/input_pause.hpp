#pragma once
// When a sorting session pauses for a lost input and when it resumes, without DDS: the driver says every so
// often which required inputs have no publisher (empty: all there); a loss pauses the session, a changed list
// is said again, a pause longer than `max_pause` ends it, and once all are back for `grace` it resumes (a peer on
// another host finds a rejoined one only at its next discovery announcement). Before the first cycle there is
// nothing in flight: the session goes on as soon as everything is there.
#include <chrono>
#include <optional>
#include <string>

namespace gpipm::sorting {

class InputPause {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Event {
    none,     // nothing new
    paused,   // paused, or the missing inputs changed: missing() names them
    gave_up,  // missing for longer than max_pause: the session ends
    back,     // every input is back; resumed after the grace
    resumed,  // going on after pause_length()
  };

  InputPause(std::chrono::duration<double> max_pause, std::chrono::duration<double> grace)
      : max_pause_(max_pause), grace_(grace) {}

  // `starting`: no cycle has begun (nothing to wait the grace for).
  Event update(const std::string& missing, Clock::time_point now, bool starting);

  bool paused() const { return paused_; }
  const std::string& missing() const { return missing_; }  // when last paused
  Clock::duration pause_length() const { return pause_length_; }  // of the pause that ended last

 private:
  std::chrono::duration<double> max_pause_, grace_;
  bool paused_ = false;
  std::string missing_;
  Clock::time_point paused_since_;
  std::optional<Clock::time_point> back_since_;
  Clock::duration pause_length_{};
};

}  // namespace gpipm::sorting
