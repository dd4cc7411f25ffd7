#pragma once
// The launcher's own lines ("[launch] ...") and its processes' lines ("[name] ..."), written whole by the monitor
// loop and the loader threads alike.
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

namespace gpipm::launch {

class LaunchOutput {
 public:
  void say(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::cout << "[launch] " << line << std::endl;
  }
  void relay(const std::string& process, const std::vector<std::string>& lines) {
    if (lines.empty()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& l : lines) std::cout << "[" << process << "] " << l << '\n';
    std::cout.flush();
  }

 private:
  std::mutex mutex_;
};

}  // namespace gpipm::launch
