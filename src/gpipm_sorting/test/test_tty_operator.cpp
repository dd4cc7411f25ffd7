// `gpipm-sort --operator tty` as a real process over DDS: the test is the coordinator (and in --forward mode the
// arm), and types the person's answers into the process's stdin.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/action_result.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#ifndef GPIPM_SORT_EXECUTABLE
#error "GPIPM_SORT_EXECUTABLE must be the path of the built gpipm-sort"
#endif

namespace msg = gpipm_interfaces::msg;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

// Both this process and the operator it starts use GPIPM_DOMAIN_ID; ctest sets it per test executable, a
// manual run gets a domain of its own here.
const bool kDomainChosen = [] {
  const char* d = std::getenv("GPIPM_DOMAIN_ID");
  if (d == nullptr || *d == '\0') setenv("GPIPM_DOMAIN_ID", "180", 1);
  return true;
}();

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
  return n;
}

// The operator process with pipes on its stdin and stdout (stderr stays the test's, for the log).
class OperatorProcess {
 public:
  explicit OperatorProcess(const std::vector<std::string>& args) {
    int in[2], out[2];
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
    std::vector<std::string> argv = {GPIPM_SORT_EXECUTABLE, "--operator", "tty"};
    argv.insert(argv.end(), args.begin(), args.end());
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::dup2(in[0], STDIN_FILENO);
      ::dup2(out[1], STDOUT_FILENO);
      std::vector<char*> c_argv;
      for (auto& a : argv) c_argv.push_back(a.data());
      c_argv.push_back(nullptr);
      ::execv(c_argv[0], c_argv.data());
      ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    stdin_ = in[1];
    stdout_ = out[0];
    ::fcntl(stdout_, F_SETFL, O_NONBLOCK);
  }
  ~OperatorProcess() {
    close_stdin();
    if (!exit_code_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    ::close(stdout_);
  }

  void type(const std::string& text) {
    ASSERT_EQ(::write(stdin_, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  }
  void close_stdin() {
    if (stdin_ >= 0) ::close(stdin_);
    stdin_ = -1;
  }
  void signal(int sig) { ::kill(pid_, sig); }

  // Reads stdout until it holds `text` `times` times; false on timeout.
  bool wait_for_output(const std::string& text, std::chrono::milliseconds timeout, std::size_t times = 1) {
    const auto end = Clock::now() + timeout;
    while (count(output_, text) < times) {
      if (Clock::now() >= end) return false;
      pump(20);
    }
    return true;
  }
  // The exit code once the process has ended, nullopt if it still runs after `timeout` (or died of a signal).
  std::optional<int> wait_for_exit(std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    while (!exit_code_ && Clock::now() < end) {
      pump(20);
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    pump(0);
    return exit_code_;
  }
  const std::string& output() {
    pump(0);
    return output_;
  }

 private:
  void pump(int wait_ms) {
    pollfd p{stdout_, POLLIN, 0};
    if (::poll(&p, 1, wait_ms) <= 0) return;
    char buffer[4096];
    for (ssize_t n; (n = ::read(stdout_, buffer, sizeof buffer)) > 0;) output_.append(buffer, static_cast<std::size_t>(n));
  }

  pid_t pid_ = -1;
  int stdin_ = -1, stdout_ = -1;
  std::optional<int> exit_code_;
  std::string output_;
};

// The coordinator's side: publishes actions, collects results; optionally also the arm behind --forward.
class Coordinator {
 public:
  explicit Coordinator(const std::string& ns) : node_("tty_operator_test", quiet()) {
    action_pub_ = node_.create_publisher<msg::SortingAction>(ns + "/action", gpipm::QoS::reliable(10));
    result_sub_ = node_.create_subscription<msg::ActionResult>(
        ns + "/result", gpipm::QoS::reliable(10), [this](const msg::ActionResult& r) {
          std::lock_guard<std::mutex> lock(mutex_);
          results_.push_back(r);
        });
  }
  ~Coordinator() {
    executor_.cancel();
    if (spinner_.joinable()) spinner_.join();
    node_.stop_callbacks();
  }

  // The arm: every action on `topic` is answered on `result_topic` by `answer`.
  void play_arm(const std::string& topic, const std::string& result_topic,
                std::function<msg::ActionResult(const msg::SortingAction&)> answer) {
    arm_result_pub_ = node_.create_publisher<msg::ActionResult>(result_topic, gpipm::QoS::reliable(10));
    arm_sub_ = node_.create_subscription<msg::SortingAction>(
        topic, gpipm::QoS::reliable(10), [this, answer](const msg::SortingAction& a) {
          {
            std::lock_guard<std::mutex> lock(mutex_);
            arm_actions_.push_back(a);
          }
          arm_result_pub_->publish(answer(a));
        });
  }

  void start() {
    executor_.add_node(node_);
    spinner_ = std::thread([this] { executor_.spin(); });
  }

  bool operator_listens() { return action_pub_->wait_for_subscriptions(1, 20s); }
  void send(const msg::SortingAction& a) { action_pub_->publish(a); }

  bool wait_for_results(std::size_t n, std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    while (Clock::now() < end) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (results_.size() >= n) return true;
      }
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
  std::vector<msg::ActionResult> results() {
    std::lock_guard<std::mutex> lock(mutex_);
    return results_;
  }
  std::vector<msg::SortingAction> arm_actions() {
    std::lock_guard<std::mutex> lock(mutex_);
    return arm_actions_;
  }

 private:
  static gpipm::NodeOptions quiet() {
    gpipm::NodeOptions o;
    o.publish_logs = false;
    o.start_parameter_services = false;
    return o;
  }

  gpipm::Node node_;
  gpipm::SingleThreadedExecutor executor_;
  std::thread spinner_;
  std::shared_ptr<gpipm::Publisher<msg::SortingAction>> action_pub_;
  std::shared_ptr<gpipm::Subscription<msg::ActionResult>> result_sub_;
  std::shared_ptr<gpipm::Publisher<msg::ActionResult>> arm_result_pub_;
  std::shared_ptr<gpipm::Subscription<msg::SortingAction>> arm_sub_;
  std::mutex mutex_;
  std::vector<msg::ActionResult> results_;
  std::vector<msg::SortingAction> arm_actions_;
};

msg::SortingAction action(std::uint64_t id, std::uint8_t kind, const std::string& bin = "") {
  msg::SortingAction a;
  a.header.frame_id = "world";
  a.action_id = id;
  a.cycle = static_cast<std::uint32_t>(id);
  a.kind = kind;
  a.track_id = static_cast<std::uint32_t>(10 + id);
  a.bin = bin;
  a.target.x = 0.12;
  a.target.y = -0.05;
  a.target.z = 0.76;
  return a;
}

}  // namespace

TEST(TtyOperator, PublishesThePersonsAnswersAndAsksEachActionOnce) {
  Coordinator coordinator("/tty_answers");
  coordinator.start();
  OperatorProcess op({"--action", "/tty_answers/action", "--result", "/tty_answers/result"});
  ASSERT_TRUE(op.wait_for_output("waiting for actions", 20s)) << op.output();
  ASSERT_TRUE(coordinator.operator_listens());

  // Two actions at once: the second waits for the first answer. The repeat of action 1 is not asked again.
  coordinator.send(action(1, msg::SortingAction::SORT, "mug"));
  coordinator.send(action(2, msg::SortingAction::ISOLATE));
  coordinator.send(action(1, msg::SortingAction::SORT, "mug"));
  ASSERT_TRUE(op.wait_for_output("done?", 10s)) << op.output();
  EXPECT_NE(op.output().find("cycle 1, action 1: put the object at (0.12, -0.05) m (track 11) into the 'mug' bin"),
            std::string::npos)
      << op.output();
  EXPECT_EQ(op.output().find("action 2:"), std::string::npos) << "asked before the first was answered:\n" << op.output();

  op.type("y\n");
  ASSERT_TRUE(op.wait_for_output("cycle 2, action 2: move the object at (0.12, -0.05) m (track 12) away from the others",
                                 10s))
      << op.output();
  op.type("what?\n");  // not an answer: asked again with the help line
  ASSERT_TRUE(op.wait_for_output("did not understand 'what?'", 10s)) << op.output();
  op.type("n the bin is full\n");
  // The early repeat of action 1 may reach the operator after action 1 was answered; it then gets the stored
  // answer again. So: action 1 answered first, every answer to it the same, action 2 answered once.
  const auto of = [](const std::vector<msg::ActionResult>& all, std::uint64_t id) {
    std::vector<msg::ActionResult> out;
    for (const auto& r : all)
      if (r.action_id == id) out.push_back(r);
    return out;
  };
  for (auto until = std::chrono::steady_clock::now() + 10s;
       of(coordinator.results(), 2).empty() && std::chrono::steady_clock::now() < until;)
    std::this_thread::sleep_for(20ms);
  auto results = coordinator.results();
  ASSERT_FALSE(results.empty());
  EXPECT_EQ(results.front().action_id, 1u);
  const auto ones = of(results, 1), twos = of(results, 2);
  ASSERT_FALSE(ones.empty());
  ASSERT_EQ(twos.size(), 1u);
  for (const auto& r : ones) {
    EXPECT_TRUE(r.success);
    EXPECT_EQ(r.track_id, 11u);
    EXPECT_EQ(r.message, "done by the operator");
  }
  EXPECT_FALSE(twos[0].success);
  EXPECT_NE(twos[0].message.find("the bin is full"), std::string::npos) << twos[0].message;
  EXPECT_NE(op.output().find("action 2: refused by the operator: the bin is full\n"), std::string::npos) << op.output();

  // A retransmission after the answer gets the same answer again, without asking the person.
  const std::size_t before = results.size();
  coordinator.send(action(1, msg::SortingAction::SORT, "mug"));
  ASSERT_TRUE(coordinator.wait_for_results(before + 1, 10s));
  results = coordinator.results();
  EXPECT_EQ(results.back().action_id, 1u);
  EXPECT_TRUE(results.back().success);
  EXPECT_EQ(count(op.output(), "cycle 1, action 1:"), 1u) << op.output();
  EXPECT_EQ(count(op.output(), "cycle 2, action 2:"), 1u) << op.output();

  op.close_stdin();
  const auto code = op.wait_for_exit(10s);
  ASSERT_TRUE(code.has_value()) << "still running 10 s after EOF:\n" << op.output();
  EXPECT_EQ(*code, 0) << op.output();
  EXPECT_NE(op.output().find("operator: 2 actions, 1 done, 1 refused\n"), std::string::npos) << op.output();
}

TEST(TtyOperator, ForwardsAnApprovedActionToTheArmAndRelaysItsResult) {
  Coordinator coordinator("/tty_forward");
  coordinator.play_arm("/tty_forward/arm/action", "/tty_forward/arm/result", [](const msg::SortingAction& a) {
    msg::ActionResult r;
    r.action_id = a.action_id;
    r.track_id = a.track_id;
    r.success = true;
    r.message = "sorted object 3 (mug) into bin " + a.bin;
    return r;
  });
  coordinator.start();
  OperatorProcess op({"--action", "/tty_forward/action", "--result", "/tty_forward/result", "--forward",
                      "/tty_forward/arm/action", "--forward-result", "/tty_forward/arm/result"});
  ASSERT_TRUE(op.wait_for_output("waiting for actions", 20s)) << op.output();
  ASSERT_TRUE(coordinator.operator_listens());

  coordinator.send(action(5, msg::SortingAction::SORT, "mug"));
  ASSERT_TRUE(op.wait_for_output("let the arm do it?", 10s)) << op.output();
  op.type("yes\n");
  ASSERT_TRUE(coordinator.wait_for_results(1, 10s)) << op.output();
  coordinator.send(action(6, msg::SortingAction::ISOLATE));
  ASSERT_TRUE(op.wait_for_output("let the arm do it?", 10s, 2)) << op.output();
  op.type("n too heavy for the gripper\n");
  ASSERT_TRUE(coordinator.wait_for_results(2, 10s)) << op.output();

  const auto arm = coordinator.arm_actions();
  ASSERT_EQ(arm.size(), 1u) << "the refused action must not reach the arm";
  EXPECT_EQ(arm[0].action_id, 5u);
  EXPECT_EQ(arm[0].bin, "mug");
  EXPECT_EQ(arm[0].track_id, 15u);
  const auto results = coordinator.results();
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].action_id, 5u);
  EXPECT_TRUE(results[0].success);
  EXPECT_NE(results[0].message.find("sorted object 3 (mug) into bin mug"), std::string::npos) << results[0].message;
  EXPECT_EQ(results[1].action_id, 6u);
  EXPECT_FALSE(results[1].success);
  EXPECT_NE(results[1].message.find("too heavy for the gripper"), std::string::npos) << results[1].message;

  op.close_stdin();
  const auto code = op.wait_for_exit(10s);
  ASSERT_TRUE(code.has_value()) << op.output();
  EXPECT_EQ(*code, 0) << op.output();
  EXPECT_NE(op.output().find("operator: 2 actions, 1 done, 1 refused; arm: 1 succeeded, 0 failed"), std::string::npos)
      << op.output();
}

TEST(TtyOperator, QuitLeavesThePendingActionUnansweredAndUnknownKindsAreRefused) {
  Coordinator coordinator("/tty_quit");
  coordinator.start();
  OperatorProcess op({"--action", "/tty_quit/action", "--result", "/tty_quit/result"});
  ASSERT_TRUE(op.wait_for_output("waiting for actions", 20s)) << op.output();
  ASSERT_TRUE(coordinator.operator_listens());

  coordinator.send(action(1, 9));  // no person can do an action nobody can describe
  ASSERT_TRUE(coordinator.wait_for_results(1, 10s)) << op.output();
  EXPECT_FALSE(coordinator.results()[0].success);
  EXPECT_EQ(coordinator.results()[0].message, "unknown action kind 9");
  coordinator.send(action(2, msg::SortingAction::SORT, "bowl"));
  ASSERT_TRUE(op.wait_for_output("done?", 10s)) << op.output();
  EXPECT_EQ(count(op.output(), "done?"), 1u) << "the unknown kind was asked:\n" << op.output();
  op.type("Q\n");
  const auto code = op.wait_for_exit(10s);
  ASSERT_TRUE(code.has_value()) << op.output();
  EXPECT_EQ(*code, 0);
  EXPECT_NE(op.output().find("operator: 2 actions, 0 done, 1 refused, 1 unanswered"), std::string::npos)
      << op.output();
  EXPECT_EQ(coordinator.results().size(), 1u);
}

TEST(TtyOperator, SigintEndsItCleanlyWithTheSummary) {
  OperatorProcess op({"--action", "/tty_sigint/action", "--result", "/tty_sigint/result"});
  ASSERT_TRUE(op.wait_for_output("waiting for actions", 20s)) << op.output();
  op.signal(SIGINT);
  const auto code = op.wait_for_exit(10s);
  ASSERT_TRUE(code.has_value()) << op.output();
  EXPECT_EQ(*code, 0);
  EXPECT_NE(op.output().find("operator: 0 actions, 0 done, 0 refused"), std::string::npos) << op.output();
}

TEST(TtyOperator, BadOptionsAreUsageErrors) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--forward", "/arm/action"}, {"--domain", "many"}, {"--domain", "300"},
        {"--colour", "red"}, {"--action"}}) {
    OperatorProcess op(args);
    const auto code = op.wait_for_exit(10s);
    ASSERT_TRUE(code.has_value()) << args[0];
    EXPECT_EQ(*code, 2) << args[0];
  }
}

TEST(TtyOperator, EndsWhenTheCoordinatorHasGone) {
  auto coordinator = std::make_unique<Coordinator>("/tty_gone");
  coordinator->start();
  OperatorProcess op({"--action", "/tty_gone/action", "--result", "/tty_gone/result"});
  ASSERT_TRUE(op.wait_for_output("waiting for actions", 20s)) << op.output();
  ASSERT_TRUE(coordinator->operator_listens());
  coordinator->send(action(1, msg::SortingAction::SORT, "mug"));
  ASSERT_TRUE(op.wait_for_output("done?", 10s)) << op.output();
  coordinator.reset();  // the session is over: its action publisher goes; stdin stays open
  const auto code = op.wait_for_exit(20s);
  ASSERT_TRUE(code.has_value()) << "still running 20 s after the coordinator went:\n" << op.output();
  EXPECT_EQ(*code, 0) << op.output();
  EXPECT_NE(op.output().find("the session has ended"), std::string::npos) << op.output();
  EXPECT_NE(op.output().find("1 unanswered"), std::string::npos) << op.output();
}
