// gpipm sort --operator tty: serves SortingActions like the simulated operator does, but asks a person. Each
// action's instruction and a prompt go to stdout; the person's line on stdin becomes the ActionResult. With
// --forward the person only approves: an approved action goes on to an arm and the arm's result is relayed.
//
// Two threads: the executor's thread only hands received messages over (inbox + wake pipe); the terminal thread
// does all printing, reading and publishing, so the dialogue never interleaves.
#include "tty_operator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <gpipm/command_line.hpp>
#include <gpipm/command_options.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm/signal_pipe.hpp>
#include <gpipm_interfaces/msg/action_result.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "gpipm_sorting/operator_dialogue.hpp"

namespace gpipm::sorting {

namespace {

namespace msg = gpipm_interfaces::msg;
using gpipm::command_line::UsageError;
using namespace std::chrono_literals;

const char* kUsage =
    "usage: gpipm sort --operator tty [--action TOPIC] [--result TOPIC] [--forward TOPIC --forward-result TOPIC]\n"
    "                                 [--domain N]\n"
    "  You are the executor: each SortingAction on --action (default /sim/action) is printed as an instruction;\n"
    "  answer y or Enter when done, n REASON if you cannot, 'n it is a CAT' or 'l CAT' (label) to refuse saying\n"
    "  what the object is (the robot learns it), s to skip, q to quit. The answer is published as the\n"
    "  ActionResult on --result (default /sim/result). With --forward, an action you accept is sent on to an arm\n"
    "  on that topic and the arm's result on --forward-result is relayed to --result. --domain: the DDS domain\n"
    "  (default GPIPM_DOMAIN_ID, else ROS_DOMAIN_ID, else 0). EOF on stdin, q or Ctrl-C end it; so does the end of\n"
    "  the session: the coordinator's publisher of --action gone for 5 s after it was there.\n";

// How long a quitting operator still relays results of actions the arm is executing.
constexpr auto kArmDrain = 5s;
// How long to wait for a reader to match before a result or a forwarded action is written.
constexpr auto kMatchWait = 2s;
// How long the coordinator's action publisher must be gone before the session counts as ended (a restarted
// coordinator comes back sooner). Checked every kPeerCheck: DDS's match count is read, not listened to, so that
// nothing reaches into the operator from DDS's threads while it is destroyed.
constexpr auto kSessionGone = 5s;
constexpr auto kPeerCheck = 250ms;

struct TtyOptions {
  std::string action_topic = "/sim/action";
  std::string result_topic = "/sim/result";
  std::string forward_topic, forward_result_topic;
  int domain_id = -1;  // -1: from the environment
  bool forwarding() const { return !forward_topic.empty(); }
};

// A topic name given empty would be refused only later, by DDS.
const CLI::Validator kNonEmpty(
    [](std::string& v) { return v.empty() ? std::string("needs a value, got an empty one") : std::string(); }, "TOPIC");

TtyOptions parse_options(const std::vector<std::string>& args) {
  TtyOptions o;
  CLI::App app;
  app.set_help_flag();  // run_tty_operator prints the usage for --help
  app.add_option("--action", o.action_topic)->check(kNonEmpty);
  app.add_option("--result", o.result_topic)->check(kNonEmpty);
  app.add_option("--forward", o.forward_topic)->check(kNonEmpty);
  app.add_option("--forward-result", o.forward_result_topic)->check(kNonEmpty);
  app.add_option("--domain", o.domain_id)->check(gpipm::command_line::whole_number(0) & CLI::Range(0, 232));
  gpipm::command_line::parse_options(app, args);
  if (o.forward_topic.empty() != o.forward_result_topic.empty())
    throw UsageError("--forward and --forward-result go together (the arm's action and result topics)");
  return o;
}

SortingActionView view_of(const msg::SortingAction& a) {
  SortingActionView v;
  v.action_id = a.action_id;
  v.cycle = a.cycle;
  v.kind = static_cast<ActionKind>(a.kind);
  v.track_id = a.track_id;
  v.bin = a.bin;
  v.x = a.target.x;
  v.y = a.target.y;
  v.z = a.target.z;
  return v;
}

void say(const std::string& text) {
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);
}

void warn(const std::string& text) { std::fprintf(stderr, "[operator] %s\n", text.c_str()); }

// Lines from a file descriptor read only when poll() says so, so that waiting for a line never blocks the
// handling of actions or signals. At EOF an unterminated last line still counts.
class LineReader {
 public:
  explicit LineReader(int fd) : fd_(fd) {}
  int fd() const { return fd_; }
  bool eof() const { return eof_; }
  // One read(); call when the descriptor is readable.
  void fill() {
    char chunk[4096];
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n > 0) buffer_.append(chunk, static_cast<std::size_t>(n));
    else if (n == 0 || (errno != EINTR && errno != EAGAIN)) eof_ = true;
  }
  std::optional<std::string> next_line() {
    const auto nl = buffer_.find('\n');
    if (nl == std::string::npos) {
      if (!eof_ || buffer_.empty()) return std::nullopt;
      std::string last;
      last.swap(buffer_);
      return last;
    }
    std::string line = buffer_.substr(0, nl);
    buffer_.erase(0, nl + 1);
    return line;
  }

 private:
  int fd_;
  bool eof_ = false;
  std::string buffer_;
};

// A pipe whose read end becomes readable when the executor thread has put something into the inbox.
class WakePipe {
 public:
  WakePipe() {
    if (::pipe2(fds_, O_CLOEXEC | O_NONBLOCK) != 0)
      throw std::runtime_error(std::string("tty operator: pipe2 failed: ") + std::strerror(errno));
  }
  ~WakePipe() {
    ::close(fds_[0]);
    ::close(fds_[1]);
  }
  WakePipe(const WakePipe&) = delete;
  WakePipe& operator=(const WakePipe&) = delete;
  int read_fd() const { return fds_[0]; }
  void wake() {
    const char b = 1;
    (void)!::write(fds_[1], &b, 1);  // a full pipe already wakes the reader
  }
  void drain() {
    char sink[64];
    while (::read(fds_[0], sink, sizeof sink) > 0) {
    }
  }

 private:
  int fds_[2] = {-1, -1};
};

class TtyOperator {
 public:
  explicit TtyOperator(const TtyOptions& options)
      : options_(options),
        context_(std::make_shared<gpipm::Context>(gpipm::Context::Options{options.domain_id, ""})),
        node_(std::make_unique<gpipm::Node>("tty_operator", gpipm::NodeOptions().with_context(context_))),
        executor_(context_) {
    result_pub_ = node_->create_publisher<msg::ActionResult>(options_.result_topic, gpipm::QoS::reliable(10));
    action_sub_ = node_->create_subscription<msg::SortingAction>(
        options_.action_topic, gpipm::QoS::reliable(10), [this](const std::shared_ptr<const msg::SortingAction>& a) {
          std::lock_guard<std::mutex> lock(inbox_mutex_);
          inbox_actions_.push_back(a);
          wake_.wake();
        });
    if (options_.forwarding()) {
      forward_pub_ = node_->create_publisher<msg::SortingAction>(options_.forward_topic, gpipm::QoS::reliable(10));
      arm_result_sub_ = node_->create_subscription<msg::ActionResult>(
          options_.forward_result_topic, gpipm::QoS::reliable(10),
          [this](const std::shared_ptr<const msg::ActionResult>& r) {
            std::lock_guard<std::mutex> lock(inbox_mutex_);
            inbox_arm_results_.push_back(r);
            wake_.wake();
          });
    }
    executor_.add_node(*node_);
  }

  ~TtyOperator() {
    executor_.cancel();
    if (spinner_.joinable()) spinner_.join();
    node_->stop_callbacks();  // the callbacks use the inbox, a member destroyed before ~Node would run
  }

  int run() {
    gpipm::SignalPipe& signals = gpipm::SignalPipe::instance();
    say("operator: waiting for actions on " + action_sub_->topic_name() + " (domain " +
        std::to_string(context_->domain_id()) + "); answers go to " + result_pub_->topic_name() +
        (options_.forwarding() ? "; approved actions go to the arm on " + forward_pub_->topic_name() : "") +
        ". q or Ctrl-D to stop.\n");
    spinner_ = std::thread([this] { executor_.spin(); });
    LineReader input(STDIN_FILENO);
    bool stop = false;
    while (!stop) {
      take_inbox();
      ask_next();
      if (session_ended()) {
        say("\noperator: nothing publishes on " + action_sub_->topic_name() + " any more: the session has ended\n");
        break;
      }
      pollfd fds[3] = {{wake_.read_fd(), POLLIN, 0}, {signals.read_fd(), POLLIN, 0}, {input.fd(), POLLIN, 0}};
      if (::poll(fds, 3, static_cast<int>(kPeerCheck.count())) < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("tty operator: poll failed: ") + std::strerror(errno));
      }
      if ((fds[1].revents & POLLIN) && signals.poll() != 0) {
        say("\n");
        break;
      }
      if (fds[2].revents & (POLLIN | POLLHUP | POLLERR | POLLNVAL)) {
        input.fill();
        while (!stop) {
          const auto line = input.next_line();
          if (!line) break;
          stop = handle_line(*line);
        }
        if (input.eof()) {
          if (!stop) say("\n");
          stop = true;
        }
      }
    }
    relay_remaining_arm_results(signals);
    say(summary() + "\n");
    return 0;
  }

 private:
  enum class State { queued, asked, forwarded, answered };
  struct Record {
    msg::SortingAction action;
    State state = State::queued;
    msg::ActionResult result;  // once answered
  };

  // True once the coordinator, seen publishing actions, has been gone for kSessionGone.
  bool session_ended() {
    if (action_sub_->remote_publisher_count() > 0) {
      coordinator_seen_ = true;
      gone_since_.reset();
      return false;
    }
    if (!coordinator_seen_) return false;
    if (!gone_since_) gone_since_ = std::chrono::steady_clock::now();
    return std::chrono::steady_clock::now() - *gone_since_ >= kSessionGone;
  }

  void take_inbox() {
    std::deque<std::shared_ptr<const msg::SortingAction>> actions;
    std::deque<std::shared_ptr<const msg::ActionResult>> arm_results;
    {
      std::lock_guard<std::mutex> lock(inbox_mutex_);
      wake_.drain();
      actions.swap(inbox_actions_);
      arm_results.swap(inbox_arm_results_);
    }
    for (const auto& a : actions) on_action(*a);
    for (const auto& r : arm_results) on_arm_result(*r);
  }

  void on_action(const msg::SortingAction& a) {
    const auto found = records_.find(a.action_id);
    if (found != records_.end()) {
      Record& known = found->second;
      if (known.action == a) {
        // A retransmission: the sender may have missed the answer, so an answered action gets it again.
        if (known.state == State::answered) publish_result(known.result);
        return;
      }
      // The same id with other content: the sender restarted and counts from 1 again. A new action.
      warn("action " + std::to_string(a.action_id) +
           " arrived again with other content; asking it as a new action (did the coordinator restart?)");
      known.action = a;
      if (known.state == State::asked) {
        say("\n" + describe_action(view_of(a)) + "\n" + answer_prompt(options_.forwarding()));
      } else if (known.state != State::queued) {
        if (known.state == State::forwarded) --forwarded_;  // the arm's late result for the old one is not relayed
        known.state = State::queued;
        queue_.push_back(a.action_id);
        ++received_;
      }
      return;
    }
    records_[a.action_id].action = a;
    ++received_;
    queue_.push_back(a.action_id);
  }

  void ask_next() {
    while (!asking_ && !queue_.empty()) {
      Record& r = records_.at(queue_.front());
      const SortingActionView view = view_of(r.action);
      if (!is_known(view.kind)) {
        // Nobody can be asked to do what nobody can describe: refused without asking.
        say(describe_action(view) + ": refused without asking\n");
        finish(r, false, "unknown action kind " + std::to_string(r.action.kind));
        ++refused_;
        queue_.pop_front();
        continue;
      }
      r.state = State::asked;
      asking_ = true;
      say(describe_action(view) + "\n" + answer_prompt(options_.forwarding()));
    }
  }

  // Returns true when the person wants to stop.
  bool handle_line(const std::string& line) {
    if (!stdin_is_terminal_) say(line + "\n");  // a terminal echoes it; a log of piped answers should show it too
    const Answer answer = parse_answer(line);
    if (answer.kind == Answer::Kind::quit) return true;
    if (!asking_) {
      // An answer must refer to an instruction the person has seen, so nothing typed ahead is kept.
      const auto begin = line.find_first_not_of(" \t\r");
      if (begin != std::string::npos) {
        const std::string typed = line.substr(begin, line.find_last_not_of(" \t\r") + 1 - begin);
        say("(no action is waiting for an answer; ignored '" + typed + "')\n");
      }
      return false;
    }
    if (answer.kind == Answer::Kind::unrecognised) {
      say("did not understand '" + answer.reason + "': " + answer_help(options_.forwarding()) + "\n" +
          answer_prompt(options_.forwarding()));
      return false;
    }
    Record& r = records_.at(queue_.front());
    queue_.pop_front();
    asking_ = false;
    if (answer.kind == Answer::Kind::done) ++done_;
    else ++refused_;
    if (answer.kind == Answer::Kind::done && options_.forwarding()) forward(r);
    else {
      finish(r, result_success(answer), result_message(answer));
      say("action " + std::to_string(r.action.action_id) + ": " + r.result.message + "\n");
    }
    return false;
  }

  void forward(Record& r) {
    if (!forward_pub_->wait_for_subscriptions(1, kMatchWait)) {
      finish(r, false, "approved by the operator, but nothing subscribes to " + forward_pub_->topic_name());
      say("no arm listens on " + forward_pub_->topic_name() + ": action " + std::to_string(r.action.action_id) +
          " answered as failed\n");
      ++arm_failed_;
      return;
    }
    r.state = State::forwarded;
    ++forwarded_;
    forward_pub_->publish(r.action);
    say("action " + std::to_string(r.action.action_id) + " sent to the arm on " + forward_pub_->topic_name() + "\n");
  }

  void on_arm_result(const msg::ActionResult& arm) {
    const auto found = records_.find(arm.action_id);
    if (found == records_.end() || found->second.state != State::forwarded) return;  // not ours, or a repeat
    --forwarded_;
    (arm.success ? arm_succeeded_ : arm_failed_)++;
    say("arm: action " + std::to_string(arm.action_id) + (arm.success ? " done" : " failed") +
        (arm.message.empty() ? "" : ": " + arm.message) + "\n");
    msg::ActionResult relayed = arm;
    relayed.message = "approved by the operator; arm: " + arm.message;
    found->second.result = relayed;
    found->second.state = State::answered;
    publish_result(relayed);
  }

  // After the person stopped: actions already with the arm still get their result relayed, for a while.
  void relay_remaining_arm_results(gpipm::SignalPipe& signals) {
    if (forwarded_ == 0) return;
    say("waiting up to " + std::to_string(kArmDrain.count()) + " s for the arm's result of " +
        std::to_string(forwarded_) + " action(s)\n");
    const auto deadline = std::chrono::steady_clock::now() + kArmDrain;
    while (forwarded_ > 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      pollfd fds[2] = {{wake_.read_fd(), POLLIN, 0}, {signals.read_fd(), POLLIN, 0}};
      if (::poll(fds, 2, static_cast<int>(left.count())) < 0 && errno != EINTR) break;
      if ((fds[1].revents & POLLIN) && signals.poll() != 0) break;
      std::deque<std::shared_ptr<const msg::ActionResult>> arm_results;
      {
        std::lock_guard<std::mutex> lock(inbox_mutex_);
        wake_.drain();
        arm_results.swap(inbox_arm_results_);
      }
      for (const auto& r : arm_results) on_arm_result(*r);
    }
  }

  void finish(Record& r, bool success, const std::string& message) {
    msg::ActionResult result;
    result.header = r.action.header;
    result.action_id = r.action.action_id;
    result.track_id = r.action.track_id;
    result.success = success;
    result.message = message;
    r.result = result;
    r.state = State::answered;
    publish_result(result);
  }

  void publish_result(const msg::ActionResult& result) {
    if (!result_pub_->wait_for_subscriptions(1, kMatchWait))
      warn("nothing subscribes to " + result_pub_->topic_name() + ": the answer to action " +
           std::to_string(result.action_id) + " is probably lost");
    result_pub_->publish(result);
  }

  std::string summary() const {
    const std::size_t unanswered = received_ - done_ - refused_;
    std::string s = "operator: " + std::to_string(received_) + " actions, " + std::to_string(done_) + " done, " +
                    std::to_string(refused_) + " refused";
    if (unanswered > 0) s += ", " + std::to_string(unanswered) + " unanswered";
    if (options_.forwarding())
      s += "; arm: " + std::to_string(arm_succeeded_) + " succeeded, " + std::to_string(arm_failed_) + " failed" +
           (forwarded_ > 0 ? ", " + std::to_string(forwarded_) + " without result" : "");
    return s;
  }

  TtyOptions options_;
  std::shared_ptr<gpipm::Context> context_;
  std::unique_ptr<gpipm::Node> node_;
  gpipm::SingleThreadedExecutor executor_;
  std::shared_ptr<gpipm::Publisher<msg::ActionResult>> result_pub_;
  std::shared_ptr<gpipm::Publisher<msg::SortingAction>> forward_pub_;
  std::shared_ptr<gpipm::Subscription<msg::SortingAction>> action_sub_;
  std::shared_ptr<gpipm::Subscription<msg::ActionResult>> arm_result_sub_;
  std::thread spinner_;

  // Filled by the executor thread, emptied by the terminal thread.
  std::mutex inbox_mutex_;
  std::deque<std::shared_ptr<const msg::SortingAction>> inbox_actions_;
  std::deque<std::shared_ptr<const msg::ActionResult>> inbox_arm_results_;
  WakePipe wake_;

  // Terminal thread only.
  std::map<std::uint64_t, Record> records_;
  std::deque<std::uint64_t> queue_;  // ids waiting to be asked; the front is being asked when asking_
  bool asking_ = false;
  bool coordinator_seen_ = false;
  std::optional<std::chrono::steady_clock::time_point> gone_since_;
  const bool stdin_is_terminal_ = ::isatty(STDIN_FILENO) == 1;
  std::size_t received_ = 0, done_ = 0, refused_ = 0;
  std::size_t forwarded_ = 0, arm_succeeded_ = 0, arm_failed_ = 0;
};

}  // namespace

const char* tty_operator_usage() { return kUsage; }

int run_tty_operator(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
  TtyOptions options;
  try {
    options = parse_options(args);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "gpipm sort --operator tty: %s\n%s", e.what(), kUsage);
    return 2;
  }
  gpipm::SignalPipe::instance();  // Ctrl-C handled from here on, before DDS starts its threads
  TtyOperator tty(options);
  return tty.run();
}

}  // namespace gpipm::sorting
