#pragma once
// A named logger with ROS severities. Lines go to stderr as "[LEVEL] [seconds] [name]: message" and, when a
// sink is set (Node sets one publishing to /rosout), to that sink too. printf-style formats are checked by the
// compiler.
#include <atomic>
#include <cstdarg>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace gpipm {

enum class LogLevel : uint8_t { Debug = 10, Info = 20, Warn = 30, Error = 40, Fatal = 50 };
const char* to_string(LogLevel level);
// "debug", "INFO", "warn", "warning", "error", "fatal" (any case); throws std::invalid_argument otherwise.
LogLevel parse_log_level(const std::string& text);
// The level new loggers start with: GPIPM_LOG_LEVEL, else info.
LogLevel default_log_level();

class Logger {
 public:
  using Sink = std::function<void(LogLevel, const std::string& name, const std::string& message)>;

  explicit Logger(std::string name, std::optional<LogLevel> level = std::nullopt);
  const std::string& name() const { return name_; }
  LogLevel level() const { return level_; }
  void set_level(LogLevel level) { level_ = level; }
  void set_sink(Sink sink);
  bool enabled(LogLevel level) const { return level >= level_; }

  void log(LogLevel level, const char* format, ...) const __attribute__((format(printf, 3, 4)));
  void debug(const char* format, ...) const __attribute__((format(printf, 2, 3)));
  void info(const char* format, ...) const __attribute__((format(printf, 2, 3)));
  void warn(const char* format, ...) const __attribute__((format(printf, 2, 3)));
  void error(const char* format, ...) const __attribute__((format(printf, 2, 3)));
  void fatal(const char* format, ...) const __attribute__((format(printf, 2, 3)));

 private:
  void vlog(LogLevel level, const char* format, va_list args) const;
  std::string name_;
  std::atomic<LogLevel> level_;
  std::shared_ptr<Sink> sink_;
  mutable std::mutex mutex_;
};

}  // namespace gpipm
