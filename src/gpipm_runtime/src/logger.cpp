#include "gpipm/logger.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <vector>

namespace gpipm {

const char* to_string(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "DEBUG";
    case LogLevel::Info: return "INFO";
    case LogLevel::Warn: return "WARN";
    case LogLevel::Error: return "ERROR";
    case LogLevel::Fatal: return "FATAL";
  }
  return "?";
}

LogLevel parse_log_level(const std::string& text) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "debug") return LogLevel::Debug;
  if (t == "info") return LogLevel::Info;
  if (t == "warn" || t == "warning") return LogLevel::Warn;
  if (t == "error") return LogLevel::Error;
  if (t == "fatal") return LogLevel::Fatal;
  throw std::invalid_argument("unknown log level '" + text + "' (expected debug, info, warn, error or fatal)");
}

LogLevel default_log_level() {
  const char* v = std::getenv("GPIPM_LOG_LEVEL");
  if (v == nullptr || *v == '\0') return LogLevel::Info;
  try {
    return parse_log_level(v);
  } catch (const std::invalid_argument&) {
    return LogLevel::Info;
  }
}

Logger::Logger(std::string name, std::optional<LogLevel> level)
    : name_(std::move(name)), level_(level.value_or(default_log_level())) {}

void Logger::set_sink(Sink sink) {
  std::lock_guard<std::mutex> lock(mutex_);
  sink_ = sink ? std::make_shared<Sink>(std::move(sink)) : nullptr;
}

void Logger::vlog(LogLevel level, const char* format, va_list args) const {
  if (!enabled(level)) return;
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::vector<char> buf(static_cast<size_t>(std::max(n, 0)) + 1);
  std::vsnprintf(buf.data(), buf.size(), format, args);
  const std::string message(buf.data());
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  std::fprintf(stderr, "[%s] [%ld.%06ld] [%s]: %s\n", to_string(level), static_cast<long>(ts.tv_sec),
               ts.tv_nsec / 1000, name_.c_str(), message.c_str());
  std::shared_ptr<Sink> sink;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sink = sink_;
  }
  if (sink) (*sink)(level, name_, message);
}

void Logger::log(LogLevel level, const char* format, ...) const {
  va_list a;
  va_start(a, format);
  vlog(level, format, a);
  va_end(a);
}

#define GPIPM_LOGGER_LEVEL_FN(fn, lvl)              \
  void Logger::fn(const char* format, ...) const { \
    va_list a;                                     \
    va_start(a, format);                           \
    vlog(lvl, format, a);                          \
    va_end(a);                                     \
  }
GPIPM_LOGGER_LEVEL_FN(debug, LogLevel::Debug)
GPIPM_LOGGER_LEVEL_FN(info, LogLevel::Info)
GPIPM_LOGGER_LEVEL_FN(warn, LogLevel::Warn)
GPIPM_LOGGER_LEVEL_FN(error, LogLevel::Error)
GPIPM_LOGGER_LEVEL_FN(fatal, LogLevel::Fatal)
#undef GPIPM_LOGGER_LEVEL_FN

}  // namespace gpipm
