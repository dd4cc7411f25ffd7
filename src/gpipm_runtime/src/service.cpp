#include "gpipm/service.hpp"

#include <cstdlib>
#include <thread>

#include "dds/ddsi/ddsi_serdata.h"

#include "gpipm/dds_error.hpp"
#include "gpipm/dds_topic.hpp"

namespace gpipm {

std::chrono::milliseconds default_service_timeout() {
  if (const char* v = std::getenv("GPIPM_SERVICE_TIMEOUT_MS"); v != nullptr && *v != '\0')
    return std::chrono::milliseconds(std::strtol(v, nullptr, 10));
  return std::chrono::milliseconds(5000);
}

ServiceEndpoints ServiceEndpoints::create(Context& ctx, const std::string& service_fqn, bool server,
                                          const char* request_type, const char* reply_type) {
  ServiceEndpoints ep;
  const ddsi_sertype* request_sertype = nullptr;
  const ddsi_sertype* reply_sertype = nullptr;
  ep.request_topic = create_dds_topic(ctx, service_fqn, NameKind::Request, request_type, &request_sertype);
  ep.reply_topic = create_dds_topic(ctx, service_fqn, NameKind::Reply, reply_type, &reply_sertype);
  ep.writer_type = server ? reply_sertype : request_sertype;
  auto qos = to_dds_qos(QoS::reliable(100));
  const dds_entity_t wt = server ? ep.reply_topic.get() : ep.request_topic.get();
  const dds_entity_t rt = server ? ep.request_topic.get() : ep.reply_topic.get();
  ep.writer = DdsEntity(dds_check_entity(dds_create_writer(ctx.participant(), wt, qos.get(), nullptr),
                                         "creating writer of service '" + service_fqn + "'"));
  ep.reader = DdsEntity(dds_check_entity(dds_create_reader(ctx.participant(), rt, qos.get(), nullptr),
                                         "creating reader of service '" + service_fqn + "'"));
  ep.read_condition = DdsEntity(dds_check_entity(dds_create_readcondition(ep.reader.get(), DDS_ANY_STATE),
                                                 "creating read condition of service '" + service_fqn + "'"));
  return ep;
}

void ServiceEndpoints::wait_for_reply_match(std::chrono::milliseconds limit) const {
  const auto end = std::chrono::steady_clock::now() + limit;
  for (;;) {
    dds_publication_matched_status_t pub{};
    dds_subscription_matched_status_t sub{};
    if (dds_get_publication_matched_status(writer.get(), &pub) < 0) return;
    if (dds_get_subscription_matched_status(reader.get(), &sub) < 0) return;
    if (pub.current_count >= sub.current_count || std::chrono::steady_clock::now() >= end) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void ServiceEndpoints::take(const std::function<void(const void*, std::size_t)>& read, const std::string& service_fqn) {
  constexpr int kBatch = 8;
  for (;;) {
    ddsi_serdata* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_takecdr(reader.get(), samples, kBatch, infos, DDS_ANY_STATE);
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        std::size_t size = 0;
        const unsigned char* bytes = raw_cdr_bytes(samples[i], &size);
        try {
          read(bytes, size);
        } catch (const gpipm_interfaces::CdrError& e) {
          if (!reported_bad_sample_)
            std::fprintf(stderr, "[service %s] dropping unreadable samples: %s\n", service_fqn.c_str(), e.what());
          reported_bad_sample_ = true;
        } catch (...) {
          for (dds_return_t j = i; j < n; ++j) ddsi_serdata_unref(samples[j]);
          throw;
        }
      }
      ddsi_serdata_unref(samples[i]);
    }
    if (n < kBatch) return;
  }
}

void ServiceEndpoints::write(ddsi_serdata* sample, const std::string& what) const {
  dds_check(dds_writecdr(writer.get(), sample), what);
}

bool ServiceEndpoints::matched() const {
  dds_publication_matched_status_t pub{};
  dds_subscription_matched_status_t sub{};
  if (dds_get_publication_matched_status(writer.get(), &pub) < 0) return false;
  if (dds_get_subscription_matched_status(reader.get(), &sub) < 0) return false;
  return pub.current_count > 0 && sub.current_count > 0;
}

}  // namespace gpipm
