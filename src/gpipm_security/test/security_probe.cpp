// A process that tries to use one topic, as whatever credentials its environment gives it (none, valid, another
// CA's, too narrow permissions): the secure-participant tests run it as the legitimate side and as the rogue.
//   security_probe pub TOPIC SECONDS   publishes "probe N" every 20 ms; prints "published N matched M"
//   security_probe sub TOPIC SECONDS   prints "reading" once its reader exists, then "received N" (N messages seen
//                                      in that time)
// Exit 0 when the topic could be used, 3 when DDS refused (the error is printed), 2 on bad arguments.
#include <gpipm/context.hpp>
#include <gpipm/dds_topic.hpp>
#include <gpipm/publisher.hpp>
#include <gpipm/qos.hpp>
#include <std_msgs/msg/string.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>
#include <thread>

int main(int argc, char** argv) {
  if (argc != 4 || (std::string(argv[1]) != "pub" && std::string(argv[1]) != "sub")) {
    std::cerr << "usage: security_probe pub|sub TOPIC SECONDS\n";
    return 2;
  }
  const std::string mode = argv[1], topic = argv[2];
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(
                                                            static_cast<long>(std::stod(argv[3]) * 1000));
  try {
    auto context = gpipm::Context::default_context();
    if (mode == "pub") {
      gpipm::Publisher<std_msgs::msg::String> pub(context, topic, gpipm::QoS::reliable());
      size_t matched = 0;
      long n = 0;
      while (std::chrono::steady_clock::now() < until) {
        std_msgs::msg::String m;
        m.data = "probe " + std::to_string(n++);
        pub.publish(m);
        matched = std::max(matched, pub.remote_subscription_count());
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      std::cout << "published " << n << " matched " << matched << std::endl;
      return 0;
    }
    using Traits = gpipm::MessageTraits<std_msgs::msg::String>;
    gpipm::DdsEntity t = gpipm::create_dds_topic(*context, topic, gpipm::NameKind::Topic, Traits::type_name, nullptr);
    const dds_entity_t reader = dds_create_reader(context->participant(), t.get(), nullptr, nullptr);
    if (reader < 0)
      throw std::runtime_error("creating a reader of " + topic + ": " + dds_strretcode(reader));
    std::cout << "reading" << std::endl;  // the test starts the publisher now
    long received = 0;
    while (std::chrono::steady_clock::now() < until) {
      void* samples[16] = {nullptr};
      dds_sample_info_t infos[16];
      const dds_return_t n = dds_take(reader, samples, infos, 16, 16);
      if (n > 0) {
        for (dds_return_t i = 0; i < n; ++i) received += infos[i].valid_data ? 1 : 0;
        dds_return_loan(reader, samples, n);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    dds_delete(reader);
    std::cout << "received " << received << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << std::endl;
    return 3;
  }
}
