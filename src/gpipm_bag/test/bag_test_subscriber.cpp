// A typed subscriber for the player's system tests: creates the topic with the installed type (idlc's
// descriptor), takes serialized samples and appends each as <uint32 size><bytes> to OUT, until COUNT
// samples arrived or TIMEOUT seconds passed. Prints "ready" once created and "received N" at the end.
//   bag_test_subscriber --topic /chatter --type std_msgs::msg::String --count N --out FILE
//                       [--timeout S] [--latched]
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "gpipm/context.hpp"
#include "gpipm/names.hpp"
#include "gpipm/raw_cdr_type.hpp"
#include "gpipm_interfaces/type_support.hpp"

int main(int argc, char** argv) {
  std::string topic = "/chatter", type = "std_msgs::msg::dds_::String_", out_path;
  long count = 1;
  double timeout = 20;
  bool latched = false;
  for (int i = 1; i + 1 < argc || (i < argc && std::string(argv[i]) == "--latched"); ++i) {
    const std::string a = argv[i];
    if (a == "--latched") latched = true;
    else if (a == "--topic") topic = argv[++i];
    else if (a == "--type") type = argv[++i];
    else if (a == "--count") count = std::stol(argv[++i]);
    else if (a == "--out") out_path = argv[++i];
    else if (a == "--timeout") timeout = std::stod(argv[++i]);
  }
  const auto* ts = gpipm_interfaces::find_type(type);
  if (!ts || out_path.empty()) {
    std::fprintf(stderr, "unknown type %s or no --out\n", type.c_str());
    return 2;
  }
  auto context = gpipm::Context::default_context();
  const dds_entity_t pp = context->participant();
  const std::string dds_topic = gpipm::to_dds_topic_name(topic, gpipm::NameKind::Topic);
  ddsi_sertype* st = gpipm::make_raw_cdr_sertype(ts->type_name);
  const dds_entity_t t = dds_create_topic_sertype(pp, dds_topic.c_str(), &st, nullptr, nullptr, nullptr);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  if (latched) dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t reader = dds_create_reader(pp, t, q, nullptr);
  dds_delete_qos(q);
  if (t < 0 || reader < 0) {
    std::fprintf(stderr, "creating the reader failed\n");
    return 1;
  }
  std::FILE* out = std::fopen(out_path.c_str(), "wb");
  if (!out) return 1;
  std::printf("ready\n");
  std::fflush(stdout);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  long received = 0;
  std::vector<unsigned char> buf;
  while (received < count && std::chrono::steady_clock::now() < deadline) {
    ddsi_serdata* samples[16] = {};
    dds_sample_info_t infos[16];
    const dds_return_t n = dds_takecdr(reader, samples, 16, infos, DDS_ANY_STATE);
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        const uint32_t size = ddsi_serdata_size(samples[i]);
        buf.resize(size);
        ddsi_serdata_to_ser(samples[i], 0, size, buf.data());
        std::fwrite(&size, sizeof size, 1, out);
        std::fwrite(buf.data(), 1, size, out);
        ++received;
      }
      ddsi_serdata_unref(samples[i]);
    }
    if (n <= 0) dds_sleepfor(DDS_MSECS(2));
  }
  std::fclose(out);
  std::printf("received %ld\n", received);
  return received >= count ? 0 : 1;
}
