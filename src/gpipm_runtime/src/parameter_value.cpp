#include "gpipm/parameter_value.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>

namespace gpipm {

const char* to_string(ParameterType type) {
  switch (type) {
    case ParameterType::NotSet: return "not set";
    case ParameterType::Bool: return "bool";
    case ParameterType::Integer: return "integer";
    case ParameterType::Double: return "double";
    case ParameterType::String: return "string";
    case ParameterType::ByteArray: return "byte array";
    case ParameterType::BoolArray: return "bool array";
    case ParameterType::IntegerArray: return "integer array";
    case ParameterType::DoubleArray: return "double array";
    case ParameterType::StringArray: return "string array";
  }
  return "unknown parameter type";
}

std::string with_article(ParameterType type) {
  if (type == ParameterType::NotSet) return "not set";
  if (type == ParameterType::Integer || type == ParameterType::IntegerArray) {
    return std::string("an ") + to_string(type);
  }
  return std::string("a ") + to_string(type);
}

bool is_array(ParameterType type) {
  switch (type) {
    case ParameterType::ByteArray:
    case ParameterType::BoolArray:
    case ParameterType::IntegerArray:
    case ParameterType::DoubleArray:
    case ParameterType::StringArray: return true;
    default: return false;
  }
}

ParameterValue::ParameterValue(const char* value) {
  if (value == nullptr) throw ParameterError("parameter value from a null const char*");
  storage_ = std::string(value);
}

ParameterValue::ParameterValue(const std::vector<const char*>& value) {
  std::vector<std::string> strings;
  strings.reserve(value.size());
  for (const char* s : value) {
    if (s == nullptr) throw ParameterError("parameter string array contains a null const char*");
    strings.emplace_back(s);
  }
  storage_ = std::move(strings);
}

bool ParameterValue::is_empty_array() const {
  return std::visit(
      [](const auto& v) {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::monostate> || std::is_same_v<V, bool> ||
                      std::is_same_v<V, std::int64_t> || std::is_same_v<V, double> ||
                      std::is_same_v<V, std::string>) {
          return false;
        } else {
          return v.empty();
        }
      },
      storage_);
}

void ParameterValue::throw_type_error(ParameterType expected) const {
  std::string shown = to_string();
  if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
  throw ParameterTypeError("cannot read " + with_article(type()) + " parameter value (" + shown +
                           ") as " + with_article(expected));
}

bool ParameterValue::get_bool() const {
  if (type() != ParameterType::Bool) throw_type_error(ParameterType::Bool);
  return std::get<bool>(storage_);
}

std::int64_t ParameterValue::get_integer() const {
  if (type() != ParameterType::Integer) throw_type_error(ParameterType::Integer);
  return std::get<std::int64_t>(storage_);
}

int ParameterValue::get_int() const {
  const std::int64_t v = get_integer();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw ParameterTypeError("integer parameter value " + std::to_string(v) +
                             " does not fit in int");
  }
  return static_cast<int>(v);
}

double ParameterValue::get_double() const {
  if (type() == ParameterType::Integer)
    return static_cast<double>(std::get<std::int64_t>(storage_));
  if (type() != ParameterType::Double) throw_type_error(ParameterType::Double);
  return std::get<double>(storage_);
}

const std::string& ParameterValue::get_string() const {
  if (type() != ParameterType::String) throw_type_error(ParameterType::String);
  return std::get<std::string>(storage_);
}

std::vector<std::uint8_t> ParameterValue::get_byte_array() const {
  if (is_empty_array()) return {};
  if (type() != ParameterType::ByteArray) throw_type_error(ParameterType::ByteArray);
  return std::get<std::vector<std::uint8_t>>(storage_);
}

std::vector<bool> ParameterValue::get_bool_array() const {
  if (is_empty_array()) return {};
  if (type() != ParameterType::BoolArray) throw_type_error(ParameterType::BoolArray);
  return std::get<std::vector<bool>>(storage_);
}

std::vector<std::int64_t> ParameterValue::get_integer_array() const {
  if (is_empty_array()) return {};
  if (type() != ParameterType::IntegerArray) throw_type_error(ParameterType::IntegerArray);
  return std::get<std::vector<std::int64_t>>(storage_);
}

std::vector<double> ParameterValue::get_double_array() const {
  if (is_empty_array()) return {};
  if (type() == ParameterType::IntegerArray) {
    const auto& ints = std::get<std::vector<std::int64_t>>(storage_);
    return std::vector<double>(ints.begin(), ints.end());
  }
  if (type() != ParameterType::DoubleArray) throw_type_error(ParameterType::DoubleArray);
  return std::get<std::vector<double>>(storage_);
}

std::vector<std::string> ParameterValue::get_string_array() const {
  if (is_empty_array()) return {};
  if (type() != ParameterType::StringArray) throw_type_error(ParameterType::StringArray);
  return std::get<std::vector<std::string>>(storage_);
}

bool operator==(const ParameterValue& a, const ParameterValue& b) {
  if (a.is_empty_array() && b.is_empty_array()) return true;
  return a.storage_ == b.storage_;
}

// ---------------------------------------------------------------------------------------------
// Scalar typing (shared by parsing and by to_string, which must quote whatever would re-parse as
// a different type).
namespace {

enum class PlainKind { Null, Bool, Integer, Double, String };

struct PlainScalar {
  PlainKind kind = PlainKind::String;
  bool bool_value = false;
  std::int64_t int_value = 0;
  double double_value = 0.0;
  bool out_of_range = false;
};

bool is_digits(const std::string& s, std::size_t begin, std::size_t end, int base) {
  if (begin >= end) return false;
  for (std::size_t i = begin; i < end; ++i) {
    const char c = s[i];
    const bool ok = base == 16  ? std::isxdigit(static_cast<unsigned char>(c)) != 0
                    : base == 8 ? (c >= '0' && c <= '7')
                                : (c >= '0' && c <= '9');
    if (!ok) return false;
  }
  return true;
}

// YAML 1.2 core schema float: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?
bool is_float_text(const std::string& s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t int_digits = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++int_digits;
  std::size_t frac_digits = 0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++frac_digits;
  }
  if (int_digits == 0 && frac_digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!is_digits(s, i, s.size(), 10)) return false;
    i = s.size();
  }
  return i == s.size();
}

// null, true/false in YAML 1.2's three spellings; false when `s` is neither.
bool classify_null_or_bool(const std::string& s, PlainScalar& r) {
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") {
    r.kind = PlainKind::Null;
    return true;
  }
  const bool is_true = s == "true" || s == "True" || s == "TRUE";
  if (is_true || s == "false" || s == "False" || s == "FALSE") {
    r.kind = PlainKind::Bool;
    r.bool_value = is_true;
    return true;
  }
  return false;
}

// Integers: decimal with optional sign, 0x hex, 0o octal. False when `s` is none.
bool classify_integer(const std::string& s, PlainScalar& r) {
  std::size_t start = 0;
  bool negative = false;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    start = 1;
  }
  int base = 0;
  std::size_t digits = start;
  if (start == 0 && s.size() > 2 && s[0] == '0' && s[1] == 'x' && is_digits(s, 2, s.size(), 16)) {
    base = 16;
    digits = 2;
  } else if (start == 0 && s.size() > 2 && s[0] == '0' && s[1] == 'o' && is_digits(s, 2, s.size(), 8)) {
    base = 8;
    digits = 2;
  } else if (is_digits(s, start, s.size(), 10)) {
    base = 10;
  }
  if (base == 0) return false;
  r.kind = PlainKind::Integer;
  // Parse the magnitude as unsigned so that INT64_MIN is representable.
  std::uint64_t magnitude = 0;
  const auto [ptr, ec] = std::from_chars(s.data() + digits, s.data() + s.size(), magnitude, base);
  (void)ptr;
  const std::uint64_t limit = negative ? std::uint64_t{1} << 63 : (std::uint64_t{1} << 63) - 1;
  if (ec != std::errc() || magnitude > limit) {
    r.out_of_range = true;
  } else if (negative) {
    r.int_value = magnitude == (std::uint64_t{1} << 63) ? std::numeric_limits<std::int64_t>::min()
                                                        : -static_cast<std::int64_t>(magnitude);
  } else {
    r.int_value = static_cast<std::int64_t>(magnitude);
  }
  return true;
}

// [-+].inf and .nan (unsigned), then the core schema's float text. False when `s` is no double.
bool classify_double(const std::string& s, PlainScalar& r) {
  const bool signed_text = s[0] == '+' || s[0] == '-';
  const std::string t = signed_text ? s.substr(1) : s;
  if (t == ".inf" || t == ".Inf" || t == ".INF") {
    r.kind = PlainKind::Double;
    r.double_value = (s[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
    return true;
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    r.kind = PlainKind::Double;
    r.double_value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (!is_float_text(s)) return false;
  r.kind = PlainKind::Double;
  const std::size_t start = s[0] == '+' ? 1 : 0;
  const auto [ptr, ec] = std::from_chars(s.data() + start, s.data() + s.size(), r.double_value);
  (void)ptr;
  if (ec == std::errc::result_out_of_range) r.out_of_range = true;
  return true;
}

PlainScalar classify_plain(const std::string& s) {
  PlainScalar r;
  if (classify_null_or_bool(s, r) || classify_integer(s, r) || classify_double(s, r)) return r;
  r.kind = PlainKind::String;
  return r;
}

// A string is written plain only when it re-parses as the same string in flow context.
bool needs_quotes(const std::string& s) {
  if (s.empty()) return true;
  if (classify_plain(s).kind != PlainKind::String) return true;
  if (s.front() == ' ' || s.back() == ' ') return true;
  static const std::string kSpecialFirst = "-?:,[]{}#&*!|>'\"%@`";
  if (kSpecialFirst.find(s.front()) != std::string::npos) return true;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ',' || c == '[' || c == ']' || c == '{' || c == '}') return true;
    if (c == ':' && (i + 1 == s.size() || s[i + 1] == ' ')) return true;
    if (c == '#' && i > 0 && s[i - 1] == ' ') return true;
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return true;
  }
  return false;
}

std::string quote_string(const std::string& s) {
  if (!needs_quotes(s)) return s;
  const bool has_control = std::any_of(
      s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
  std::string out;
  if (!has_control) {
    out += '\'';
    for (char c : s) {
      if (c == '\'') out += '\'';
      out += c;
    }
    out += '\'';
    return out;
  }
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02x",
                        static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

std::string format_double(double d) {
  if (std::isnan(d)) return ".nan";
  if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, d);
  (void)ec;
  std::string s(buf, ptr);
  // Keep it a double when read back: "2" -> "2.0".
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

template <class Vector, class Format>
std::string format_array(const Vector& values, Format format) {
  std::string out = "[";
  bool first = true;
  for (const auto& v : values) {
    if (!first) out += ", ";
    first = false;
    out += format(v);
  }
  out += "]";
  return out;
}

int line_of(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }
int column_of(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().column + 1; }

[[noreturn]] void throw_at(const YAML::Node& node, const std::string& message) {
  throw ParameterYamlError(message, line_of(node), column_of(node));
}

const char* const kTagStr = "tag:yaml.org,2002:str";
const char* const kTagInt = "tag:yaml.org,2002:int";
const char* const kTagFloat = "tag:yaml.org,2002:float";
const char* const kTagBool = "tag:yaml.org,2002:bool";
const char* const kTagBinary = "tag:yaml.org,2002:binary";
const char* const kTagNull = "tag:yaml.org,2002:null";
const char* const kTagSeq = "tag:yaml.org,2002:seq";

std::string short_text(const std::string& s) {
  return s.size() > 40 ? "'" + s.substr(0, 37) + "...'" : "'" + s + "'";
}

ParameterValue scalar_from_yaml(const YAML::Node& node) {
  const std::string& tag = node.Tag();
  const std::string& text = node.Scalar();
  if (tag == "!" || tag == kTagStr) return ParameterValue(text);
  if (tag == kTagBinary) {
    std::vector<unsigned char> bytes = YAML::DecodeBase64(text);
    if (bytes.empty() && !text.empty())
      throw_at(node, "invalid base64 in !!binary value " + short_text(text));
    return ParameterValue(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
  }
  if (tag != "?" && tag != kTagInt && tag != kTagFloat && tag != kTagBool) {
    throw_at(node, "unsupported YAML tag '" + tag + "' on value " + short_text(text) +
                       " (use !!str, !!int, !!float, !!bool or !!binary)");
  }
  const PlainScalar plain = classify_plain(text);
  if (plain.out_of_range) throw_at(node, "number " + short_text(text) + " is out of range");
  if (tag == kTagInt && plain.kind != PlainKind::Integer) {
    throw_at(node, "value " + short_text(text) + " is tagged !!int but is not an integer");
  }
  if (tag == kTagFloat && plain.kind != PlainKind::Double && plain.kind != PlainKind::Integer) {
    throw_at(node, "value " + short_text(text) + " is tagged !!float but is not a number");
  }
  if (tag == kTagBool && plain.kind != PlainKind::Bool) {
    throw_at(node, "value " + short_text(text) + " is tagged !!bool but is not true or false");
  }
  switch (plain.kind) {
    case PlainKind::Null: throw_at(node, "value is null; a parameter needs a value");
    case PlainKind::Bool: return ParameterValue(plain.bool_value);
    case PlainKind::Integer:
      if (tag == kTagFloat) return ParameterValue(static_cast<double>(plain.int_value));
      return ParameterValue(plain.int_value);
    case PlainKind::Double: return ParameterValue(plain.double_value);
    case PlainKind::String: break;
  }
  return ParameterValue(text);
}

ParameterValue sequence_from_yaml(const YAML::Node& node) {
  if (node.Tag() != "?" && node.Tag() != kTagSeq && !node.Tag().empty()) {
    throw_at(node, "unsupported YAML tag '" + node.Tag() + "' on a sequence");
  }
  std::vector<ParameterValue> elements;
  std::optional<ParameterType> kind;
  ParameterType first_type = ParameterType::NotSet;
  bool saw_integer = false;
  bool saw_double = false;
  std::size_t index = 0;
  for (const YAML::Node& element : node) {
    const std::string where = "array element [" + std::to_string(index) + "]";
    if (element.IsNull()) throw_at(element, where + " is null");
    if (element.IsSequence()) {
      throw_at(element, where + " is a nested sequence; arrays must hold scalars");
    }
    if (element.IsMap()) throw_at(element, where + " is a map; arrays must hold scalars");
    ParameterValue value = scalar_from_yaml(element);
    ParameterType t = value.type();
    if (t == ParameterType::ByteArray) {
      throw_at(element, where + " is !!binary; arrays must hold plain scalars");
    }
    saw_integer = saw_integer || t == ParameterType::Integer;
    saw_double = saw_double || t == ParameterType::Double;
    // Integers and doubles mix into a double array.
    const ParameterType group = t == ParameterType::Integer ? ParameterType::Double : t;
    if (!kind) {
      kind = group;
      first_type = t;
    } else if (*kind != group) {
      throw_at(element, "mixed array: " + where + " (" + short_text(element.Scalar()) + ") is " +
                            with_article(t) + " but element [0] is " + with_article(first_type) +
                            "; arrays must be homogeneous");
    }
    elements.push_back(std::move(value));
    ++index;
  }
  if (!kind) return ParameterValue(std::vector<std::string>{});
  switch (*kind) {
    case ParameterType::Bool: {
      std::vector<bool> v;
      for (const auto& e : elements) v.push_back(e.get<bool>());
      return ParameterValue(std::move(v));
    }
    case ParameterType::Double: {
      if (!saw_double) {
        std::vector<std::int64_t> v;
        for (const auto& e : elements) v.push_back(e.get<std::int64_t>());
        return ParameterValue(std::move(v));
      }
      std::vector<double> v;
      for (const auto& e : elements) v.push_back(e.get<double>());
      return ParameterValue(std::move(v));
    }
    case ParameterType::String: {
      std::vector<std::string> v;
      for (const auto& e : elements) v.push_back(e.get<std::string>());
      return ParameterValue(std::move(v));
    }
    default: break;
  }
  throw_at(node, "unsupported array element type");
}

}  // namespace

std::string ParameterValue::to_string() const {
  return std::visit(
      [](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::monostate>) {
          return "~";
        } else if constexpr (std::is_same_v<V, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<V, std::int64_t>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<V, double>) {
          return format_double(v);
        } else if constexpr (std::is_same_v<V, std::string>) {
          return quote_string(v);
        } else if constexpr (std::is_same_v<V, std::vector<std::uint8_t>>) {
          if (v.empty()) return "[]";
          return "!!binary " + YAML::EncodeBase64(v.data(), v.size());
        } else if constexpr (std::is_same_v<V, std::vector<bool>>) {
          return format_array(v, [](bool b) { return std::string(b ? "true" : "false"); });
        } else if constexpr (std::is_same_v<V, std::vector<std::int64_t>>) {
          return format_array(v, [](std::int64_t i) { return std::to_string(i); });
        } else if constexpr (std::is_same_v<V, std::vector<double>>) {
          return format_array(v, format_double);
        } else {
          return format_array(v, quote_string);
        }
      },
      storage_);
}

std::ostream& operator<<(std::ostream& out, const ParameterValue& value) {
  return out << value.to_string();
}

ParameterValue parameter_value_from_yaml(const YAML::Node& node) {
  if (!node.IsDefined()) throw ParameterYamlError("value is missing", 0, 0);
  if (node.IsNull()) throw_at(node, "value is null; a parameter needs a value");
  if (node.IsMap()) throw_at(node, "value is a map; a parameter value is a scalar or an array");
  if (node.IsSequence()) return sequence_from_yaml(node);
  return scalar_from_yaml(node);
}

ParameterValue parse_parameter_value(const std::string& text) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParameterYamlError("invalid parameter value " + short_text(text) + ": " + e.msg,
                             e.mark.is_null() ? 0 : e.mark.line + 1,
                             e.mark.is_null() ? 0 : e.mark.column + 1);
  }
  if (node.IsNull()) {
    throw ParameterYamlError("parameter value " + short_text(text) +
                                 " is empty or null; quote it ('') for an empty string",
                             1, 1);
  }
  try {
    return parameter_value_from_yaml(node);
  } catch (const ParameterYamlError& e) {
    throw ParameterYamlError("invalid parameter value " + short_text(text) + ": " + e.what(),
                             e.line(), e.column());
  }
}

}  // namespace gpipm
