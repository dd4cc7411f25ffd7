#pragma once
// Request/reply over a pair of topics ("rq/<name>Request", "rr/<name>Reply"), the ROS 2 "service", framed as
// rmw_cyclonedds frames it: every request carries a RequestId (the client's writer id and a sequence number) in
// front of its payload, and the reply repeats it, so a client picks out its own replies; ROS 2 clients and
// services interoperate with ours. Calls always have a timeout; the client waits on its own waitset, so a call
// never needs an executor (and cannot deadlock one).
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
#include <cstdio>
#include <stdexcept>
#include <string>

#include "gpipm/context.hpp"
#include "gpipm/dds_entity.hpp"
#include "gpipm/dds_error.hpp"
#include "gpipm/qos.hpp"
#include "gpipm/serialized_message.hpp"
#include "gpipm/waitable.hpp"

namespace gpipm {

class TimeoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The DDS entities of one side of a request/reply pair (no types involved).
struct ServiceEndpoints {
  DdsEntity request_topic, reply_topic, writer, reader, read_condition;
  const ddsi_sertype* writer_type = nullptr;  // the raw CDR type of what `writer` writes
  // Server: reads requests, writes replies. Client: writes requests, reads replies.
  static ServiceEndpoints create(Context& ctx, const std::string& service_fqn, bool server, const char* request_type,
                                 const char* reply_type);
  bool matched() const;  // writer and reader both matched with the other side
  // Server side: discovery can be one-sided for a moment (the client sees us before we see its reply reader), and
  // a reply written then would be lost. Waits (bounded) until the reply writer matches as many readers as the
  // request reader matches writers.
  void wait_for_reply_match(std::chrono::milliseconds limit) const;
  // Takes what the reader has, a batch at a time, and hands each valid sample's bytes to `read`. A sample that
  // `read` rejects with CdrError is dropped and reported once per endpoint.
  void take(const std::function<void(const void* bytes, std::size_t size)>& read, const std::string& service_fqn);
  // Writes the serdata (consumes the reference); throws DdsError naming the service.
  void write(ddsi_serdata* sample, const std::string& what) const;

 private:
  bool reported_bad_sample_ = false;
};

std::chrono::milliseconds default_service_timeout();

template <class Req, class Rep>
class Service : public Waitable {
 public:
  using Handler = std::function<void(const Req&, Rep&)>;

  Service(std::shared_ptr<Context> context, const std::string& service_fqn, Handler handler)
      : context_(std::move(context)), name_(service_fqn), handler_(std::move(handler)) {
    ep_ = ServiceEndpoints::create(*context_, service_fqn, true, MessageTraits<Req>::type_name,
                                   MessageTraits<Rep>::type_name);
  }
  const std::string& service_name() const { return name_; }
  const ServiceEndpoints& endpoints() const { return ep_; }
  void conditions(std::vector<dds_entity_t>& out) const override { out.push_back(ep_.read_condition.get()); }

  bool collect() override {
    ep_.take(
        [this](const void* bytes, std::size_t size) {
          Pending p;
          p.id = deserialize_request(bytes, size, p.request);
          std::lock_guard<std::mutex> lock(mutex_);
          pending_.push_back(std::move(p));
        },
        name_);
    std::lock_guard<std::mutex> lock(mutex_);
    return !pending_.empty();
  }

  void execute() override {
    for (;;) {
      Pending p;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (pending_.empty()) return;
        p = std::move(pending_.front());
        pending_.pop_front();
      }
      Rep rep;
      handler_(p.request, rep);
      ep_.wait_for_reply_match(std::chrono::milliseconds(500));
      ep_.write(serialize_request(ep_.writer_type, p.id, rep), "sending reply of service '" + name_ + "'");
    }
  }

 private:
  struct Pending {
    RequestId id;
    Req request;
  };
  std::shared_ptr<Context> context_;
  std::string name_;
  Handler handler_;
  ServiceEndpoints ep_;
  std::mutex mutex_;
  std::deque<Pending> pending_;
};

template <class Req, class Rep>
class Client {
 public:
  Client(std::shared_ptr<Context> context, const std::string& service_fqn)
      : context_(std::move(context)), name_(service_fqn) {
    ep_ = ServiceEndpoints::create(*context_, service_fqn, false, MessageTraits<Req>::type_name,
                                   MessageTraits<Rep>::type_name);
    // As rmw_cyclonedds: the request writer's instance handle, unique in this process, names this client.
    dds_instance_handle_t handle = 0;
    dds_check(dds_get_instance_handle(ep_.writer.get(), &handle), "naming client of service '" + name_ + "'");
    writer_id_ = handle;
    waitset_ = DdsEntity(dds_check_entity(dds_create_waitset(context_->participant()), "creating client waitset"));
    dds_check(dds_waitset_attach(waitset_.get(), ep_.read_condition.get(), 0), "attaching client reader");
  }

  const std::string& service_name() const { return name_; }
  const ServiceEndpoints& endpoints() const { return ep_; }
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
  Rep call(const Req& request, std::chrono::milliseconds timeout = default_service_timeout()) {
    std::lock_guard<std::mutex> lock(call_mutex_);
    const auto end = std::chrono::steady_clock::now() + timeout;
    if (!wait_for_service(timeout))
      throw TimeoutError("service '" + name_ + "' is not available (waited " + std::to_string(timeout.count()) +
                         " ms)");
    const RequestId id{writer_id_, ++sequence_};
    ep_.write(serialize_request(ep_.writer_type, id, request), "sending request to service '" + name_ + "'");
    for (;;) {
      std::optional<Rep> mine;
      ep_.take(
          [&](const void* bytes, std::size_t size) {
            Rep rep;
            if (deserialize_request(bytes, size, rep) == id) mine = std::move(rep);  // others are other clients'
          },
          name_);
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
  uint64_t writer_id_ = 0;
  int64_t sequence_ = 0;
  std::mutex call_mutex_;
};

}  // namespace gpipm
