#include "json_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace gpipm::bag::detail {

std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= data[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

namespace {

// Length of the valid UTF-8 sequence starting at s[i], or 0 if it is not one.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = 0;
  std::uint32_t min = 0;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0) n = 2, min = 0x80;
  else if ((c & 0xF0) == 0xE0) n = 3, min = 0x800;
  else if ((c & 0xF8) == 0xF0) n = 4, min = 0x10000;
  else return 0;
  if (i + n > s.size()) return 0;
  std::uint32_t cp = c & (0x7F >> n);
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    cp = cp << 6 | (b(i + k) & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

template <class T>
void append_integer(std::string& out, T value) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

void append_block_element(std::string& out, const DecodedValue& v, std::size_t i) {
  switch (v.element) {
    case PrimitiveKind::boolean: out += v.data[i] ? "true" : "false"; break;
    case PrimitiveKind::char8: append_json_string(out, std::string_view(reinterpret_cast<const char*>(v.data + i), 1)); break;
    case PrimitiveKind::float32:
    case PrimitiveKind::float64:
      append_json_number(out, v.number_as_double(i), v.element == PrimitiveKind::float32);
      break;
    case PrimitiveKind::int8:
    case PrimitiveKind::int16:
    case PrimitiveKind::int32:
    case PrimitiveKind::int64: append_integer(out, v.number_as_int64(i)); break;
    default: append_integer(out, v.number_as_uint64(i)); break;
  }
}

}  // namespace

void append_json_string(std::string& out, std::string_view text) {
  out += '"';
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
      ++i;
    } else if (c < 0x20) {
      switch (c) {
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default: {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        }
      }
      ++i;
    } else if (c < 0x80) {
      out += static_cast<char>(c);
      ++i;
    } else if (const std::size_t n = utf8_length(text, i)) {
      out.append(text.data() + i, n);
      i += n;
    } else {
      out += "\\ufffd";
      ++i;
    }
  }
  out += '"';
}

void append_json_number(std::string& out, double value, bool is_float32) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buf[40];
  const auto r = is_float32 ? std::to_chars(buf, buf + sizeof buf, static_cast<float>(value))
                            : std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

void append_json(std::string& out, const DecodedValue& v, const JsonOptions& options) {
  using Kind = DecodedValue::Kind;
  switch (v.kind) {
    case Kind::boolean: out += v.boolean ? "true" : "false"; return;
    case Kind::signed_integer: append_integer(out, v.signed_integer); return;
    case Kind::unsigned_integer: append_integer(out, v.unsigned_integer); return;
    case Kind::real: append_json_number(out, v.real, v.is_float32); return;
    case Kind::text: append_json_string(out, v.text); return;
    case Kind::enumerator:
      if (v.text.empty()) append_integer(out, v.signed_integer);  // a value the enum does not name
      else append_json_string(out, v.text);
      return;
    case Kind::bytes:
      if (!options.full_bytes && v.count > options.byte_summary_limit) {
        char hash[20];
        std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(v.data, v.count)));
        out += "{\"bytes\": ";
        append_integer(out, v.count);
        out += ", \"fnv1a\": \"";
        out += hash;
        out += "\"}";
        return;
      }
      out += '[';
      for (std::size_t i = 0; i < v.count; ++i) {
        if (i) out += ',';
        append_integer(out, static_cast<unsigned>(v.data[i]));
      }
      out += ']';
      return;
    case Kind::numbers:
      out += '[';
      for (std::size_t i = 0; i < v.count; ++i) {
        if (i) out += ", ";
        append_block_element(out, v, i);
      }
      out += ']';
      return;
    case Kind::list:
      out += '[';
      for (std::size_t i = 0; i < v.items.size(); ++i) {
        if (i) out += ", ";
        append_json(out, v.items[i], options);
      }
      out += ']';
      return;
    case Kind::structure:
      out += '{';
      for (std::size_t i = 0; i < v.fields.size(); ++i) {
        if (i) out += ", ";
        append_json_string(out, v.fields[i].name);
        out += ": ";
        append_json(out, v.fields[i].value, options);
      }
      out += '}';
      return;
  }
}

}  // namespace gpipm::bag::detail
