#include "gpipm_bag/recorder.hpp"

#include <dds/ddsi/ddsi_serdata.h>
#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "gpipm/dds_entity.hpp"
#include "gpipm/dds_error.hpp"
#include "gpipm/names.hpp"
#include "gpipm/raw_cdr_type.hpp"
#include "gpipm_bag/mcap_error.hpp"
#include "gpipm_bag/rosbag2_conventions.hpp"
#include "gpipm_interfaces/type_names.hpp"
#include "gpipm_interfaces/type_support.hpp"
#include "sample_queue.hpp"
#include "session_metadata.hpp"

namespace gpipm::bag {
namespace {

using Clock = std::chrono::steady_clock;

struct WriterQos {
  bool reliable = false;
  bool transient_local = false;
  std::int32_t depth = 1;
};

std::string guid_hex(const dds_guid_t& g) {
  char out[33];
  for (int i = 0; i < 16; ++i) std::snprintf(out + 2 * i, 3, "%02x", g.v[i]);
  return out;
}

WriterQos writer_qos(const dds_qos_t* qos) {
  WriterQos w;
  dds_reliability_kind_t rel = DDS_RELIABILITY_BEST_EFFORT;
  dds_duration_t block = 0;
  if (dds_qget_reliability(qos, &rel, &block)) w.reliable = rel == DDS_RELIABILITY_RELIABLE;
  dds_durability_kind_t dur = DDS_DURABILITY_VOLATILE;
  if (dds_qget_durability(qos, &dur)) w.transient_local = dur != DDS_DURABILITY_VOLATILE;
  dds_history_kind_t hk = DDS_HISTORY_KEEP_LAST;
  std::int32_t depth = 1;
  if (dds_qget_history(qos, &hk, &depth)) w.depth = hk == DDS_HISTORY_KEEP_ALL ? -1 : depth;
  if (w.transient_local) {
    // What a late joiner receives is the durability service's history, not the writer's.
    dds_duration_t cleanup = 0;
    dds_history_kind_t shk = DDS_HISTORY_KEEP_LAST;
    std::int32_t sdepth = 1, a = 0, b = 0, c = 0;
    if (dds_qget_durability_service(qos, &cleanup, &shk, &sdepth, &a, &b, &c))
      w.depth = shk == DDS_HISTORY_KEEP_ALL ? -1 : sdepth;
  }
  return w;
}

// Releases what dds_takecdr handed out, however the scope is left.
class TakenSamples {
 public:
  TakenSamples(ddsi_serdata** samples, dds_return_t n) : samples_(samples), n_(n < 0 ? 0 : n) {}
  ~TakenSamples() {
    for (dds_return_t i = 0; i < n_; ++i) ddsi_serdata_unref(samples_[i]);
  }
  TakenSamples(const TakenSamples&) = delete;
  TakenSamples& operator=(const TakenSamples&) = delete;

 private:
  ddsi_serdata** samples_;
  dds_return_t n_;
};

// Returns loaned built-in samples however the scope is left.
class BuiltinLoan {
 public:
  BuiltinLoan(dds_entity_t reader, void** samples, dds_return_t n) : reader_(reader), samples_(samples), n_(n) {}
  ~BuiltinLoan() {
    if (n_ > 0) (void)dds_return_loan(reader_, samples_, n_);
  }
  BuiltinLoan(const BuiltinLoan&) = delete;
  BuiltinLoan& operator=(const BuiltinLoan&) = delete;

 private:
  dds_entity_t reader_;
  void** samples_;
  dds_return_t n_;
};

}  // namespace

// One DDS topic being recorded.
struct RecordedTopic {
  std::string dds_name, name, type_name;
  std::map<std::string, WriterQos> writers;  // by writer GUID
  DdsEntity topic, reader, read_condition;
  bool reliable = false, transient_local = false;
  BagTopic bag_topic;  // how the files describe it, queued for the writer with the first reader
  std::size_t bag_index = 0;
  bool registered = false;
  std::uint32_t sequence = 0;
  std::atomic<std::uint64_t> received{0};
  std::uint64_t dropped_by_earlier_readers = 0;
  std::uint64_t bytes = 0;

  std::uint64_t dropped() const {
    std::uint64_t n = dropped_by_earlier_readers;
    if (reader) {
      dds_sample_lost_status_t lost{};
      if (dds_get_sample_lost_status(reader.get(), &lost) == DDS_RETCODE_OK) n += lost.total_count;
      dds_sample_rejected_status_t rejected{};
      if (dds_get_sample_rejected_status(reader.get(), &rejected) == DDS_RETCODE_OK) n += rejected.total_count;
    }
    return n;
  }
  std::string qos_text() const {
    return std::string(reliable ? "reliable" : "best_effort") + (transient_local ? " transient_local" : " volatile");
  }
};

class Recorder::Impl {
 public:
  Impl(dds_entity_t participant, RecorderOptions options)
      : participant_(participant), options_(std::move(options)), queue_(options_.max_queue_bytes) {
    if (options_.writer.profile.empty()) options_.writer.profile = "ros2";  // rosbag2's profile: ROS 2 types, CDR
    session_ = detail::session_metadata(participant_, options_.session_metadata);
    attachments_ = detail::read_attachments(options_.attachments);
    publications_ = DdsEntity(dds_check_entity(
        dds_create_reader(participant_, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
        "creating a reader of DCPSPublication"));
    waitset_ = DdsEntity(dds_check_entity(dds_create_waitset(participant_), "creating the recorder's waitset"));
    wake_ = DdsEntity(dds_check_entity(dds_create_guardcondition(participant_), "creating the recorder's guard"));
    dds_check(dds_waitset_attach(waitset_.get(), wake_.get(), 0), "attaching the guard condition");
  }

  ~Impl() { request_stop(); }

  void request_stop() {
    std::uint64_t unset = 0;
    stop_time_ns_.compare_exchange_strong(unset, now_ns());
    stop_.store(true);
    if (wake_) (void)dds_set_guardcondition(wake_.get(), true);
  }

  void run() {
    bag_ = std::make_unique<SplitBagWriter>(options_.output, options_.writer, options_.split,
                                            std::vector<std::pair<std::string, KeyValueMap>>{{"gpipm.session", session_}});
    for (const auto& [name, bytes] : attachments_) bag_->add_attachment(name, "text/plain", now_ns(), bytes);
    bag_->set_on_close([this](McapWriter& w) { w.add_metadata("gpipm.recording.counts", counts_metadata()); });
    {
      std::lock_guard<std::mutex> lock(files_mutex_);
      files_ = bag_->files();
    }
    std::thread writer([this] { write_loop(); });
    try {
      take_loop();
    } catch (...) {
      queue_.finish();
      writer.join();
      throw;
    }
    queue_.finish();
    writer.join();
    bag_->close();
    {
      std::lock_guard<std::mutex> lock(files_mutex_);
      files_ = bag_->files();
    }
    if (!write_error_.empty()) throw McapError(write_error_);
  }

  std::vector<TopicCounts> counts() const {
    std::lock_guard<std::mutex> lock(topics_mutex_);
    std::vector<TopicCounts> out;
    for (const auto& [dds_name, t] : topics_)
      out.push_back({t->name, gpipm_interfaces::ros_type_name(t->type_name), t->qos_text(), t->received.load(), t->dropped()});
    return out;
  }

  std::vector<std::string> files() const {
    std::lock_guard<std::mutex> lock(files_mutex_);
    return files_;
  }

 private:
  static std::uint64_t now_ns() { return static_cast<std::uint64_t>(dds_time()); }

  KeyValueMap counts_metadata() const {
    KeyValueMap m;
    for (const TopicCounts& c : counts()) {
      m[c.topic + ".received"] = std::to_string(c.received);
      m[c.topic + ".dropped"] = std::to_string(c.dropped);
      m[c.topic + ".qos"] = c.qos;
    }
    return m;
  }

  void write_loop() {
    while (auto item = queue_.pop()) {
      if (!write_error_.empty()) continue;
      try {
        if (item->new_topic) {
          bag_->add_topic(std::move(*item->new_topic));
        } else {
          item->sample.with_bytes([&](const std::uint8_t* data, std::size_t size) {
            bag_->write(item->topic_index, item->sequence, item->log_time, item->publish_time, data, size);
          });
          std::lock_guard<std::mutex> lock(files_mutex_);
          if (bag_->files().size() != files_.size()) files_ = bag_->files();
        }
      } catch (const std::exception& e) {
        write_error_ = e.what();
        std::fprintf(stderr, "[record] writing failed, stopping: %s\n", e.what());
        queue_.close();
        request_stop();
      }
    }
  }

  void take_loop() {
    auto next_discovery = Clock::now();
    auto next_progress = Clock::now() + options_.progress_period;
    const auto started = Clock::now();
    while (!stop_.load()) {
      if (Clock::now() >= next_discovery) {
        discover();
        next_discovery = Clock::now() + options_.discovery_period;
      }
      wait_and_take(options_.discovery_period);
      if (options_.progress_period.count() > 0 && Clock::now() >= next_progress) {
        print_progress(started, false);
        next_progress = Clock::now() + options_.progress_period;
      }
    }
    if (!write_error_.empty()) return;
    // Drain: what DDS received before the stop, then what writers sent before it that is still on its
    // way (retransmissions). Samples sent after the stop are not recorded: a topic publishing faster than
    // the quiet period would otherwise keep the recording going until drain_limit.
    (void)dds_set_guardcondition(wake_.get(), false);
    take_everything_received();
    const std::uint64_t sent_before = stop_time_ns_.load();
    const auto stop_time = Clock::now();
    auto last_sample = stop_time;
    while (Clock::now() - last_sample < options_.drain_quiet && Clock::now() - stop_time < options_.drain_limit) {
      if (wait_and_take(std::chrono::milliseconds(50), sent_before) > 0) last_sample = Clock::now();
    }
    if (options_.progress_period.count() > 0) print_progress(started, true);
  }

  // The topics are never removed, so their addresses outlive the lock; taking happens outside it (the
  // writer thread takes the lock when a split file closes, and taking may wait for that thread).
  void take_everything_received() {
    std::vector<RecordedTopic*> topics;
    {
      std::lock_guard<std::mutex> lock(topics_mutex_);
      for (auto& [name, t] : topics_)
        if (t->reader) topics.push_back(t.get());
    }
    for (RecordedTopic* t : topics) take_all(*t, kAnyTime);
  }

  // Takes what the triggered readers hold, keeping samples with a source time up to `sent_before`.
  std::size_t wait_and_take(std::chrono::milliseconds timeout, std::uint64_t sent_before = kAnyTime) {
    dds_attach_t triggered[64];
    const dds_return_t n = dds_waitset_wait(waitset_.get(), triggered, 64, DDS_MSECS(timeout.count()));
    if (n < 0) throw DdsError(n, "waiting for samples to record");
    std::size_t taken = 0;
    for (dds_return_t i = 0; i < n && i < 64; ++i) {
      if (triggered[i] == 0) continue;  // the guard condition: a stop request
      taken += take_all(*reinterpret_cast<RecordedTopic*>(triggered[i]), sent_before);
    }
    return taken;
  }

  std::size_t take_all(RecordedTopic& t, std::uint64_t sent_before) {
    constexpr int kBatch = 32;
    std::size_t total = 0;
    for (;;) {
      ddsi_serdata* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_takecdr(t.reader.get(), samples, kBatch, infos, DDS_ANY_STATE);
      if (n < 0) throw DdsError(n, "taking serialized samples of " + t.name);
      TakenSamples release(samples, n);
      const std::uint64_t log_time = now_ns();
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;  // a dispose or unregister: no payload to store
        if (static_cast<std::uint64_t>(infos[i].source_timestamp) > sent_before) continue;  // sent after the stop
        detail::QueuedItem item;
        item.topic_index = t.bag_index;
        item.sequence = t.sequence++;
        item.log_time = log_time;
        item.publish_time = static_cast<std::uint64_t>(infos[i].source_timestamp);
        item.sample = detail::SerializedSample(samples[i]);
        t.bytes += item.sample.size();
        t.received.fetch_add(1);
        if (!queue_.push(std::move(item))) return total;
        ++total;
      }
      if (n < kBatch) return total;
    }
  }

  void print_progress(Clock::time_point started, bool final) {
    std::uint64_t messages = 0, bytes = 0, dropped = 0;
    std::size_t topics = 0;
    {
      std::lock_guard<std::mutex> lock(topics_mutex_);
      for (const auto& [n, t] : topics_) {
        messages += t->received.load();
        bytes += t->bytes;
        dropped += t->dropped();
        ++topics;
      }
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    const bool tty = isatty(2);
    std::fprintf(stderr, "%s[record] %.1f s  %zu topics  %" PRIu64 " messages  %.1f MB  %" PRIu64 " dropped%s%s",
                 tty ? "\r" : "", seconds, topics, messages, bytes / 1e6, dropped, final ? "  (stopped)" : "",
                 tty && !final ? "" : "\n");
  }

  // Reads what DCPSPublication delivered since last time: new writers, and writers that left.
  void discover() {
    constexpr int kBatch = 32;
    for (;;) {
      void* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(publications_.get(), samples, infos, kBatch, kBatch);
      if (n < 0) throw DdsError(n, "taking DCPSPublication samples");
      BuiltinLoan loan(publications_.get(), samples, n);
      for (dds_return_t i = 0; i < n; ++i) {
        auto* ep = static_cast<dds_builtintopic_endpoint_t*>(samples[i]);
        const std::string key = guid_hex(ep->key);
        if (infos[i].instance_state != DDS_IST_ALIVE) {
          writer_left(key);
          continue;
        }
        if (infos[i].valid_data) writer_seen(key, ep);
      }
      if (n < kBatch) return;
    }
  }

  bool wanted(const std::string& dds_topic, std::string& name) const {
    const auto ros = from_dds_topic_name(dds_topic);
    if (!ros) return false;  // DDS topics that are not ours (built-in, foreign prefixes)
    if (ros->second != NameKind::Topic && !options_.include_services) return false;
    name = ros->first;
    return options_.selection.selects(name);
  }

  void writer_left(const std::string& key) {
    std::lock_guard<std::mutex> lock(topics_mutex_);
    for (auto& [n, t] : topics_) t->writers.erase(key);
  }

  void writer_seen(const std::string& key, dds_builtintopic_endpoint_t* ep) {
    if (!ep->topic_name || !ep->type_name) return;
    std::string name;
    if (!wanted(ep->topic_name, name)) return;
    const WriterQos qos = writer_qos(ep->qos);
    std::unique_lock<std::mutex> lock(topics_mutex_);
    auto it = topics_.find(ep->topic_name);
    if (it == topics_.end()) {
      if (unresolvable_.count(ep->topic_name)) return;
      lock.unlock();
      std::unique_ptr<RecordedTopic> t;
      try {
        t = create_topic(ep, name);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "[record] not recording %s: %s\n", name.c_str(), e.what());
        unresolvable_.insert(ep->topic_name);
        return;
      }
      lock.lock();
      it = topics_.emplace(ep->topic_name, std::move(t)).first;
    }
    RecordedTopic& t = *it->second;
    t.writers[key] = qos;
    const bool reliable = all_writers(t, [](const WriterQos& w) { return w.reliable; });
    const bool latched = all_writers(t, [](const WriterQos& w) { return w.transient_local; });
    if (!t.reader || (t.reliable && !reliable) || (t.transient_local && !latched)) {
      // First writer, or one the current reader cannot match (it offers less): (re)create the reader.
      if (t.reader)
        std::fprintf(stderr, "[record] %s: a writer offers %s%s; recreating the reader to match it\n", t.name.c_str(),
                     reliable ? "reliable" : "best effort", latched ? " transient-local" : " volatile");
      lock.unlock();
      create_reader(t, reliable, latched);
    }
  }

  template <class Pred>
  static bool all_writers(const RecordedTopic& t, Pred pred) {
    for (const auto& [k, w] : t.writers)
      if (!pred(w)) return false;
    return !t.writers.empty();
  }

  // The topic with the raw CDR type of the writer's type name, as rmw_cyclonedds reads: the bytes are recorded as
  // they came, whoever wrote them (gpipm, a ROS 2 node, any DDS application with a keyless type). The schema is the
  // installed definition of that type name when there is one; other types are recorded without a schema.
  std::unique_ptr<RecordedTopic> create_topic(dds_builtintopic_endpoint_t* ep, const std::string& name) {
    auto t = std::make_unique<RecordedTopic>();
    t->dds_name = ep->topic_name;
    t->name = name;
    t->type_name = ep->type_name;
    ddsi_sertype* st = gpipm::make_raw_cdr_sertype(t->type_name);
    t->topic = DdsEntity(dds_check_entity(
        dds_create_topic_sertype(participant_, t->dds_name.c_str(), &st, nullptr, nullptr, nullptr),
        "creating topic " + t->dds_name));
    BagTopic bag_topic;
    bag_topic.topic = name;
    // As rosbag2 records: the schema is named by the ROS 2 type and holds its .msg definitions.
    bag_topic.type_name = gpipm_interfaces::ros_type_name(t->type_name);
    std::string resolution = "installed_type";
    if (const auto* installed = gpipm_interfaces::find_type(t->type_name)) {
      bag_topic.schema_text = installed->ros2msg_schema;
      bag_topic.schema_encoding = "ros2msg";
    } else {
      resolution = "none";
      std::fprintf(stderr, "[record] %s: %s is not a type this gpipm knows; recording its samples without a schema\n",
                   name.c_str(), t->type_name.c_str());
    }
    bag_topic.channel_metadata = {{"dds_topic", t->dds_name}, {"type_resolution", resolution}};
    t->bag_topic = std::move(bag_topic);
    return t;
  }

  void create_reader(RecordedTopic& t, bool reliable, bool latched) {
    if (t.reader) {
      t.dropped_by_earlier_readers = t.dropped();
      (void)dds_waitset_detach(waitset_.get(), t.read_condition.get());
      t.read_condition.reset();
      t.reader.reset();
    }
    std::int32_t depth = 1;
    for (const auto& [k, w] : t.writers) depth = std::max(depth, w.depth < 0 ? 1000 : w.depth);
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_SECS(1));
    dds_qset_durability(q, latched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    // Keep all: a slow disk makes reliable writers wait instead of losing samples.
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    const dds_data_representation_id_t reprs[] = {DDS_DATA_REPRESENTATION_XCDR1, DDS_DATA_REPRESENTATION_XCDR2};
    dds_qset_data_representation(q, 2, reprs);
    const dds_entity_t reader = dds_create_reader(participant_, t.topic.get(), q, nullptr);
    dds_delete_qos(q);
    t.reader = DdsEntity(dds_check_entity(reader, "creating a reader of " + t.name));
    t.read_condition = DdsEntity(dds_check_entity(dds_create_readcondition(t.reader.get(), DDS_ANY_STATE),
                                                  "creating a read condition for " + t.name));
    dds_check(dds_waitset_attach(waitset_.get(), t.read_condition.get(), reinterpret_cast<dds_attach_t>(&t)),
              "attaching " + t.name + " to the waitset");
    t.reliable = reliable;
    t.transient_local = latched;
    if (!t.registered) {
      t.registered = true;
      // The writer numbers topics in the order they are queued.
      t.bag_index = next_bag_index_++;
      KeyValueMap& meta = t.bag_topic.channel_metadata;
      meta["history_depth"] = std::to_string(depth);
      meta["reliability"] = reliable ? "reliable" : "best_effort";
      meta["durability"] = latched ? "transient_local" : "volatile";
      std::vector<OfferedQos> offered;
      for (const auto& [key, w] : t.writers) offered.push_back(OfferedQos{w.reliable, w.transient_local, w.depth});
      meta["offered_qos_profiles"] = offered_qos_profiles_yaml(offered);
      detail::QueuedItem item;
      item.new_topic = t.bag_topic;
      queue_.push(std::move(item));
      std::fprintf(stderr, "[record] recording %s (%s, %s)\n", t.name.c_str(), t.bag_topic.type_name.c_str(),
                   t.qos_text().c_str());
    }
  }

  dds_entity_t participant_;
  RecorderOptions options_;
  detail::SampleQueue queue_;
  KeyValueMap session_;
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> attachments_;
  DdsEntity publications_, waitset_, wake_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> stop_time_ns_{0};  // dds_time() of the first stop request
  static constexpr std::uint64_t kAnyTime = ~std::uint64_t{0};

  mutable std::mutex topics_mutex_;
  std::map<std::string, std::unique_ptr<RecordedTopic>> topics_;  // by DDS topic name
  std::set<std::string> unresolvable_;
  std::size_t next_bag_index_ = 0;

  std::unique_ptr<SplitBagWriter> bag_;
  std::string write_error_;
  mutable std::mutex files_mutex_;
  std::vector<std::string> files_;
};

Recorder::Recorder(dds_entity_t participant, RecorderOptions options)
    : impl_(std::make_unique<Impl>(participant, std::move(options))) {}
Recorder::~Recorder() = default;
void Recorder::run() { impl_->run(); }
void Recorder::request_stop() { impl_->request_stop(); }
std::vector<TopicCounts> Recorder::counts() const { return impl_->counts(); }
std::vector<std::string> Recorder::files() const { return impl_->files(); }

std::string format_counts(const std::vector<TopicCounts>& counts) {
  std::size_t wt = 5, wy = 4, wq = 3;
  for (const auto& c : counts) {
    wt = std::max(wt, c.topic.size());
    wy = std::max(wy, c.type_name.size());
    wq = std::max(wq, c.qos.size());
  }
  std::ostringstream out;
  char line[1024];
  std::snprintf(line, sizeof line, "  %-*s  %-*s  %-*s  %10s  %8s\n", int(wt), "topic", int(wy), "type", int(wq), "qos",
                "received", "dropped");
  out << line;
  for (const auto& c : counts) {
    std::snprintf(line, sizeof line, "  %-*s  %-*s  %-*s  %10" PRIu64 "  %8" PRIu64 "\n", int(wt), c.topic.c_str(),
                  int(wy), c.type_name.c_str(), int(wq), c.qos.c_str(), c.received, c.dropped);
    out << line;
  }
  return out.str();
}

}  // namespace gpipm::bag
