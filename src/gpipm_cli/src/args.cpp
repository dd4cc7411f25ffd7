#include <algorithm>
#include <cstdlib>

#include "cli.hpp"

namespace gpipm::cli {

bool Args::flag(const std::string& name) {
  auto it = std::find(words_.begin(), words_.end(), name);
  if (it == words_.end()) return false;
  words_.erase(it);
  return true;
}

std::optional<std::string> Args::option(const std::string& name, const std::string& short_name) {
  auto all = options(name, short_name);
  if (all.empty()) return std::nullopt;
  return all.back();
}

std::vector<std::string> Args::options(const std::string& name, const std::string& short_name) {
  std::vector<std::string> values;
  for (size_t i = 0; i < words_.size();) {
    const std::string& w = words_[i];
    if (w == name || (!short_name.empty() && w == short_name)) {
      if (i + 1 >= words_.size()) throw UsageError("option " + w + " needs a value");
      values.push_back(words_[i + 1]);
      words_.erase(words_.begin() + static_cast<long>(i), words_.begin() + static_cast<long>(i) + 2);
    } else if (w.rfind(name + "=", 0) == 0) {
      values.push_back(w.substr(name.size() + 1));
      words_.erase(words_.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
  return values;
}

double Args::number(const std::string& name, double fallback) {
  auto v = option(name);
  if (!v) return fallback;
  char* end = nullptr;
  const double d = std::strtod(v->c_str(), &end);
  if (end == v->c_str() || *end != '\0') throw UsageError("option " + name + " expects a number, got '" + *v + "'");
  return d;
}

std::vector<std::string> Args::positionals() const {
  for (const auto& w : words_)
    if (w.size() > 1 && w[0] == '-' && w.find(":=") == std::string::npos) throw UsageError("unknown option " + w);
  return words_;
}

}  // namespace gpipm::cli
