#include "gpipm_container/substitution.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <gpipm/component_loader.hpp>

namespace gpipm::launch {

namespace fs = std::filesystem;

// The component loader's prefixes: $(find-pkg-share) finds exactly the packages the container finds.
std::optional<std::string> find_package_share(const std::string& package) {
  if (package.empty()) return std::nullopt;
  for (const std::string& prefix : component_search_prefixes()) {
    std::error_code error;
    const fs::path share = fs::path(prefix) / "share" / package;
    if (fs::is_directory(share, error)) return share.lexically_normal().string();
  }
  return std::nullopt;
}

namespace {

class Substituter {
 public:
  Substituter(const std::string& text, const SubstitutionContext& context)
      : text_(text), context_(context) {}

  std::string run() {
    std::string result;
    while (pos_ < text_.size()) {
      if (at_open()) {
        result += substitution();
      } else {
        result += text_[pos_++];
      }
    }
    return result;
  }

 private:
  bool at_open() const { return text_.compare(pos_, 2, "$(") == 0; }

  // Parses "$(name args...)" at pos_ and returns its value.
  std::string substitution() {
    const std::size_t start = pos_;
    pos_ += 2;
    std::vector<std::string> words;
    while (true) {
      while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      if (pos_ >= text_.size()) {
        throw SubstitutionError("unbalanced '$(' in '" + text_ + "': missing ')'", start);
      }
      if (text_[pos_] == ')') {
        ++pos_;
        break;
      }
      words.push_back(word(start));
    }
    const std::string raw = text_.substr(start, pos_ - start);
    if (words.empty()) throw SubstitutionError("empty substitution " + raw, start);
    return evaluate(words, raw, start);
  }

  // One whitespace-separated argument: literal characters, 'quoted text' and nested "$(...)".
  std::string word(std::size_t start) {
    std::string result;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (std::isspace(static_cast<unsigned char>(c)) || c == ')') break;
      if (at_open()) {
        result += substitution();
      } else if (c == '\'') {
        const std::size_t close = text_.find('\'', pos_ + 1);
        if (close == std::string::npos) {
          throw SubstitutionError("unterminated quote in substitution in '" + text_ + "'", start);
        }
        result += text_.substr(pos_ + 1, close - pos_ - 1);
        pos_ = close + 1;
      } else {
        result += c;
        ++pos_;
      }
    }
    return result;
  }

  std::string evaluate(const std::vector<std::string>& words, const std::string& raw,
                       std::size_t start) const {
    const std::string& name = words[0];
    const std::size_t arguments = words.size() - 1;
    auto expect_arguments = [&](std::size_t min, std::size_t max, const char* usage) {
      if (arguments < min || arguments > max) {
        throw SubstitutionError("wrong number of arguments in " + raw + " (usage: " + usage + ")",
                                start);
      }
    };
    if (name == "var") {
      expect_arguments(1, 1, "$(var NAME)");
      const std::string& variable = words[1];
      if (context_.variables != nullptr) {
        auto it = context_.variables->find(variable);
        if (it != context_.variables->end()) return it->second;
      }
      std::string known;
      if (context_.variables != nullptr) {
        for (const auto& [key, value] : *context_.variables)
          known += (known.empty() ? "" : ", ") + key;
      }
      throw SubstitutionError("unknown launch argument '" + variable + "' in " + raw +
                                  " (defined so far: " + (known.empty() ? "none" : known) + ")",
                              start);
    }
    if (name == "env") {
      expect_arguments(1, 2, "$(env NAME [DEFAULT])");
      if (const char* value = std::getenv(words[1].c_str())) return value;
      if (arguments == 2) return words[2];
      throw SubstitutionError(
          "environment variable '" + words[1] + "' is not set and " + raw + " has no default",
          start);
    }
    if (name == "dirname") {
      expect_arguments(0, 0, "$(dirname)");
      if (context_.current_file.empty()) {
        throw SubstitutionError(raw + " used without a current launch file", start);
      }
      return fs::absolute(context_.current_file).lexically_normal().parent_path().string();
    }
    if (name == "find-pkg-share") {
      expect_arguments(1, 1, "$(find-pkg-share PACKAGE)");
      const std::optional<std::string> share =
          context_.resolver ? context_.resolver(words[1]) : find_package_share(words[1]);
      if (!share) {
        throw SubstitutionError(
            "package '" + words[1] + "' not found for " + raw +
                (context_.resolver ? std::string()
                                   : " (searched share/" + words[1] +
                                         " under the install prefixes of GPIPM_PREFIX_PATH, CMAKE_PREFIX_PATH and "
                                         "COLCON_PREFIX_PATH)"),
            start);
      }
      return *share;
    }
    throw SubstitutionError("unknown substitution '" + name + "' in " + raw +
                                " (expected var, env, dirname or find-pkg-share)",
                            start);
  }

  const std::string& text_;
  const SubstitutionContext& context_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string substitute(const std::string& text, const SubstitutionContext& context) {
  if (text.find("$(") == std::string::npos) return text;
  return Substituter(text, context).run();
}

}  // namespace gpipm::launch
