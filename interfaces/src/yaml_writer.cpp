#include "gpipm_interfaces/yaml_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace gpipm_interfaces {
namespace {

constexpr std::size_t kItemIndent = 2;  // width of "- "

template <class T>
void append_integer(std::string& out, T value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

template <class T>
void append_floating(std::string& out, T value) {
  if (std::isnan(value)) {
    out += ".nan";
    return;
  }
  if (std::isinf(value)) {
    out += value > 0 ? ".inf" : "-.inf";
    return;
  }
  char buffer[64];
  // Shortest text that reads back as the same value.
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  const std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  out += text;
  // Keep it a float for YAML readers: "1" would come back as an integer.
  if (text.find_first_of(".e") == std::string_view::npos) {
    out += ".0";
  }
}

bool is_plain_safe(std::string_view value) {
  if (value.empty()) {
    return false;
  }
  const char first = value.front();
  if (!((first >= 'a' && first <= 'z') || (first >= 'A' && first <= 'Z') || first == '_' ||
        first == '/')) {
    return false;  // digits, signs, quotes, YAML indicators
  }
  for (const char c : value) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '/' || c == '.' || c == '-';
    if (!ok) {
      return false;
    }
  }
  // Words common YAML readers (PyYAML, YAML 1.1) turn into booleans or null. Single-letter
  // "y"/"n" stay plain: PyYAML reads them as strings, and point fields are called "y".
  static constexpr std::string_view kSpecial[] = {"true", "false", "yes", "no", "on", "off", "null"};
  std::string lower(value);
  for (char& c : lower) {
    if (c >= 'A' && c <= 'Z') {
      c = static_cast<char>(c - 'A' + 'a');
    }
  }
  for (const auto word : kSpecial) {
    if (lower == word) {
      return false;
    }
  }
  return true;
}

}  // namespace

YamlWriter::YamlWriter(const YamlOptions& options) : options_(options) {
  if (options_.indent < 1) {
    options_.indent = 1;
  }
}

void YamlWriter::begin_map(std::string_view key) {
  start_line();
  append_key(key);
  out_ += '\n';
  column_ += static_cast<std::size_t>(options_.indent);
}

void YamlWriter::end_map() { column_ -= static_cast<std::size_t>(options_.indent); }

std::size_t YamlWriter::begin_sequence(std::string_view key, std::size_t size) {
  start_line();
  append_key(key);
  out_ += size == 0 ? " []\n" : "\n";
  return shown_count(size);
}

void YamlWriter::begin_item() {
  item_pending_ = true;
  column_ += kItemIndent;
}

void YamlWriter::end_item() {
  column_ -= kItemIndent;
  if (item_pending_) {  // the item wrote nothing
    out_.append(column_, ' ');
    out_ += "- {}\n";
    item_pending_ = false;
  }
}

void YamlWriter::end_sequence(std::size_t size, std::size_t shown) {
  if (shown < size) {
    out_.append(column_, ' ');
    out_ += "- ";
    append_more(size - shown);
    out_ += '\n';
  }
}

std::string YamlWriter::take() {
  std::string result;
  result.swap(out_);
  column_ = 0;
  item_pending_ = false;
  return result;
}

std::size_t YamlWriter::shown_count(std::size_t size) const noexcept {
  return size < options_.max_array_elements ? size : options_.max_array_elements;
}

void YamlWriter::start_line() {
  if (item_pending_) {
    out_.append(column_ - kItemIndent, ' ');
    out_ += "- ";
    item_pending_ = false;
  } else {
    out_.append(column_, ' ');
  }
}

void YamlWriter::append_key(std::string_view key) {
  out_ += key;
  out_ += ':';
}

void YamlWriter::append_more(std::size_t hidden) {
  out_ += "... (";
  append_integer(out_, hidden);
  out_ += " more)";
}

void YamlWriter::append_scalar(std::string& out, bool value) { out += value ? "true" : "false"; }
void YamlWriter::append_scalar(std::string& out, int8_t value) { append_integer(out, int{value}); }
void YamlWriter::append_scalar(std::string& out, uint8_t value) { append_integer(out, unsigned{value}); }
void YamlWriter::append_scalar(std::string& out, int16_t value) { append_integer(out, value); }
void YamlWriter::append_scalar(std::string& out, uint16_t value) { append_integer(out, value); }
void YamlWriter::append_scalar(std::string& out, int32_t value) { append_integer(out, value); }
void YamlWriter::append_scalar(std::string& out, uint32_t value) { append_integer(out, value); }
void YamlWriter::append_scalar(std::string& out, int64_t value) { append_integer(out, value); }
void YamlWriter::append_scalar(std::string& out, uint64_t value) { append_integer(out, value); }
void YamlWriter::append_scalar(std::string& out, float value) { append_floating(out, value); }
void YamlWriter::append_scalar(std::string& out, double value) { append_floating(out, value); }

void YamlWriter::append_scalar(std::string& out, std::string_view value) {
  if (is_plain_safe(value)) {
    out += value;
    return;
  }
  out += '"';
  for (const char c : value) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (byte < 0x20 || byte == 0x7f) {
          char escape[5];
          std::snprintf(escape, sizeof(escape), "\\x%02x", byte);
          out += escape;
        } else {
          out += c;  // UTF-8 passes through
        }
    }
  }
  out += '"';
}

}  // namespace gpipm_interfaces
