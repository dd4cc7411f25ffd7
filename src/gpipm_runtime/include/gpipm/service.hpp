#pragma once
// Request/reply over a pair of topics ("rq/<name>Request", "rr/<name>Reply"), the ROS 2 "service". Every request
// carries a RequestHeader {client_id, sequence_number} that the reply repeats, so a client picks out its own
// replies. Calls always have a timeout; the client waits on its own waitset, so a call never needs an executor
// (and cannot deadlock one).
#include <gpipm_interfaces/message_traits.hpp>

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <atomic>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "gpipm/context.hpp"
#include "gpipm/dds_entity.hpp"
#include "gpipm/dds_error.hpp"
#include "gpipm/qos.hpp"
#include "gpipm/waitable.hpp"

namespace gpipm {

class TimeoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The DDS entities of one side of a request/reply pair (no types involved).
struct ServiceEndpoints {
  DdsEntity request_topic, reply_topic, writer, reader, read_condition;
  // Server: reads requests, writes replies. Client: writes requests, reads replies.
  static ServiceEndpoints create(Context& ctx, const std::string& service_fqn, bool server,
                                 const char* request_type, const dds_topic_descriptor_t* request_desc,
                                 const char* reply_type, const dds_topic_descriptor_t* reply_desc);
  bool matched() const;  // writer and reader both matched with the other side
  // Server side: discovery can be one-sided for a moment (the client sees us before we see its reply reader), and
  // a reply written then would be lost. Waits (bounded) until the reply writer matches as many readers as the
  // request reader matches writers.
  void wait_for_reply_match(std::chrono::milliseconds limit) const;
};

std::chrono::milliseconds default_service_timeout();

template <class Req, class Rep>
class Service : public Waitable {
  using ReqTraits = MessageTraits<Req>;
  using RepTraits = MessageTraits<Rep>;

 public:
  using Handler = std::function<void(const Req&, Rep&)>;

  Service(std::shared_ptr<Context> context, const std::string& service_fqn, Handler handler)
      : context_(std::move(context)), name_(service_fqn), handler_(std::move(handler)) {
    ep_ = ServiceEndpoints::create(*context_, service_fqn, true, ReqTraits::type_name, ReqTraits::descriptor(),
                                   RepTraits::type_name, RepTraits::descriptor());
  }
  const std::string& service_name() const { return name_; }
  void conditions(std::vector<dds_entity_t>& out) const override { out.push_back(ep_.read_condition.get()); }

  bool collect() override {
    void* samples[8] = {nullptr};
    dds_sample_info_t infos[8];
    for (;;) {
      const dds_return_t n = dds_take(ep_.reader.get(), samples, infos, 8, 8);
      if (n <= 0) break;
      DdsLoan loan(ep_.reader.get(), samples, n);
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        Req r;
        ReqTraits::from_c(*static_cast<const typename ReqTraits::CType*>(samples[i]), r);
        std::lock_guard<std::mutex> lock(mutex_);
        pending_.push_back(std::move(r));
      }
      if (n < 8) break;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    return !pending_.empty();
  }

  void execute() override {
    for (;;) {
      Req req;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (pending_.empty()) return;
        req = std::move(pending_.front());
        pending_.pop_front();
      }
      Rep rep;
      handler_(req, rep);
      rep.header = req.header;
      ep_.wait_for_reply_match(std::chrono::milliseconds(500));
      CArena arena;
      typename RepTraits::CType c{};
      RepTraits::to_c(rep, c, arena);
      dds_check(dds_write(ep_.writer.get(), &c), "sending reply of service '" + name_ + "'");
    }
  }

 private:
  std::shared_ptr<Context> context_;
  std::string name_;
  Handler handler_;
  ServiceEndpoints ep_;
  std::mutex mutex_;
  std::deque<Req> pending_;
};

template <class Req, class Rep>
class Client {
  using ReqTraits = MessageTraits<Req>;
  using RepTraits = MessageTraits<Rep>;

 public:
  Client(std::shared_ptr<Context> context, const std::string& service_fqn)
      : context_(std::move(context)), name_(service_fqn) {
    ep_ = ServiceEndpoints::create(*context_, service_fqn, false, ReqTraits::type_name, ReqTraits::descriptor(),
                                   RepTraits::type_name, RepTraits::descriptor());
    static std::atomic<uint64_t> counter{0};
    client_id_ = context_->process_id() + "/" + std::to_string(++counter);
    waitset_ = DdsEntity(dds_check_entity(dds_create_waitset(context_->participant()), "creating client waitset"));
    dds_check(dds_waitset_attach(waitset_.get(), ep_.read_condition.get(), 0), "attaching client reader");
  }

  const std::string& service_name() const { return name_; }
  bool service_is_ready() const { return ep_.matched(); }
  bool wait_for_service(std::chrono::milliseconds timeout) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!ep_.matched()) {
      if (std::chrono::steady_clock::now() >= end || !context_->ok()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  // Sends the request and waits for its reply. Throws TimeoutError naming the service when none arrives.
  Rep call(Req request, std::chrono::milliseconds timeout = default_service_timeout()) {
    std::lock_guard<std::mutex> lock(call_mutex_);
    const auto end = std::chrono::steady_clock::now() + timeout;
    if (!wait_for_service(timeout))
      throw TimeoutError("service '" + name_ + "' is not available (waited " + std::to_string(timeout.count()) +
                         " ms)");
    request.header.client_id = client_id_;
    request.header.sequence_number = ++sequence_;
    {
      CArena arena;
      typename ReqTraits::CType c{};
      ReqTraits::to_c(request, c, arena);
      dds_check(dds_write(ep_.writer.get(), &c), "sending request to service '" + name_ + "'");
    }
    for (;;) {
      void* samples[8] = {nullptr};
      dds_sample_info_t infos[8];
      const dds_return_t n = dds_take(ep_.reader.get(), samples, infos, 8, 8);
      DdsLoan loan(ep_.reader.get(), samples, n);
      std::optional<Rep> mine;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        const auto* c = static_cast<const typename RepTraits::CType*>(samples[i]);
        Rep rep;
        RepTraits::from_c(*c, rep);
        if (rep.header.client_id == client_id_ && rep.header.sequence_number == sequence_) mine = std::move(rep);
      }
      if (mine) return std::move(*mine);
      const auto left = end - std::chrono::steady_clock::now();
      if (!context_->ok()) throw TimeoutError("call to service '" + name_ + "' interrupted: shutdown");
      if (left <= std::chrono::nanoseconds(0))
        throw TimeoutError("no reply from service '" + name_ + "' within " + std::to_string(timeout.count()) +
                           " ms");
      dds_attach_t x;
      // Short slices, so that a shutdown interrupts the wait.
      const auto slice = std::min<std::chrono::nanoseconds>(left, std::chrono::milliseconds(100));
      (void)dds_waitset_wait(waitset_.get(), &x, 1, slice.count());
    }
  }

 private:
  std::shared_ptr<Context> context_;
  std::string name_;
  ServiceEndpoints ep_;
  DdsEntity waitset_;
  std::string client_id_;
  int64_t sequence_ = 0;
  std::mutex call_mutex_;
};

}  // namespace gpipm
