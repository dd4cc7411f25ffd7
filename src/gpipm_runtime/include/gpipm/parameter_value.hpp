// A typed parameter value (bool, int64, double, string, and arrays), as in ROS 2.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace YAML {
class Node;
}

namespace gpipm {

// The order matches the alternatives of ParameterValue's variant.
enum class ParameterType {
  NotSet,
  Bool,
  Integer,
  Double,
  String,
  ByteArray,
  BoolArray,
  IntegerArray,
  DoubleArray,
  StringArray
};

// "not set", "bool", "integer", "double", "string", "byte array", "bool array", ...
const char* to_string(ParameterType type);

// "a string", "an integer", "a double array": for messages such as "... is a string".
std::string with_article(ParameterType type);

// True for the five array types.
bool is_array(ParameterType type);

class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A value was read or assigned as a type it does not have.
class ParameterTypeError : public ParameterError {
 public:
  using ParameterError::ParameterError;
};

// A YAML node cannot be a parameter value. line()/column() are the 1-based position of the
// offending node in its document (0 when the node has no position, e.g. built in memory).
class ParameterYamlError : public ParameterError {
 public:
  ParameterYamlError(const std::string& message, int line, int column)
      : ParameterError(message), line_(line), column_(column) {}
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  int line_;
  int column_;
};

// Conversion rules: an Integer may be read as a Double and an IntegerArray as a DoubleArray
// (2 -> 2.0); an empty array has no element type and reads as any array type. Nothing else
// is converted: reading a string as an integer throws ParameterTypeError.
class ParameterValue {
 public:
  using Storage =
      std::variant<std::monostate, bool, std::int64_t, double, std::string,
                   std::vector<std::uint8_t>, std::vector<bool>, std::vector<std::int64_t>,
                   std::vector<double>, std::vector<std::string>>;

  ParameterValue() = default;
  ParameterValue(bool value) : storage_(value) {}
  template <class Int, std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool> &&
                                            !std::is_same_v<Int, char>,
                                        int> = 0>
  ParameterValue(Int value) : storage_(to_int64(value)) {}
  template <class Float, std::enable_if_t<std::is_floating_point_v<Float>, int> = 0>
  ParameterValue(Float value) : storage_(static_cast<double>(value)) {}
  ParameterValue(const char* value);
  ParameterValue(std::nullptr_t) = delete;
  ParameterValue(std::string value) : storage_(std::move(value)) {}
  ParameterValue(std::vector<std::uint8_t> value) : storage_(std::move(value)) {}
  ParameterValue(std::vector<bool> value) : storage_(std::move(value)) {}
  ParameterValue(std::vector<std::int64_t> value) : storage_(std::move(value)) {}
  template <class Int,
            std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool> &&
                                 !std::is_same_v<Int, char> && !std::is_same_v<Int, std::uint8_t> &&
                                 !std::is_same_v<Int, std::int64_t>,
                             int> = 0>
  ParameterValue(const std::vector<Int>& value) : storage_(to_int64_vector(value)) {}
  ParameterValue(std::vector<double> value) : storage_(std::move(value)) {}
  ParameterValue(const std::vector<float>& value)
      : storage_(std::vector<double>(value.begin(), value.end())) {}
  ParameterValue(std::vector<std::string> value) : storage_(std::move(value)) {}
  ParameterValue(const std::vector<const char*>& value);

  ParameterType type() const { return static_cast<ParameterType>(storage_.index()); }
  bool is_set() const { return type() != ParameterType::NotSet; }
  // An array of any type with no elements.
  bool is_empty_array() const;

  // T is one of bool, int64_t (or int, range-checked), double (or float), std::string,
  // std::vector<uint8_t|bool|int64_t|double|std::string>. Throws ParameterTypeError naming
  // the expected and the actual type.
  template <class T>
  T get() const;

  // YAML flow form that parse_parameter_value() reads back to an equal value:
  // true, 3, 2.0, 1e-05, .inf, abc, 'true', '3', [1, 2], ['a b', c], !!binary AQID.
  std::string to_string() const;

  const Storage& storage() const { return storage_; }

  // Same type and same value; two empty arrays are equal whatever their element type.
  friend bool operator==(const ParameterValue& a, const ParameterValue& b);
  friend bool operator!=(const ParameterValue& a, const ParameterValue& b) { return !(a == b); }

 private:
  template <class Int>
  static std::int64_t to_int64(Int value) {
    if constexpr (std::is_unsigned_v<Int> && sizeof(Int) >= sizeof(std::int64_t)) {
      if (value > static_cast<std::make_unsigned_t<std::int64_t>>(
                      std::numeric_limits<std::int64_t>::max())) {
        throw ParameterTypeError("integer parameter value " + std::to_string(value) +
                                 " does not fit in int64");
      }
    }
    return static_cast<std::int64_t>(value);
  }
  template <class Int>
  static std::vector<std::int64_t> to_int64_vector(const std::vector<Int>& values) {
    std::vector<std::int64_t> result;
    result.reserve(values.size());
    for (Int v : values) result.push_back(to_int64(v));
    return result;
  }
  [[noreturn]] void throw_type_error(ParameterType expected) const;

  bool get_bool() const;
  std::int64_t get_integer() const;
  int get_int() const;
  double get_double() const;
  const std::string& get_string() const;
  std::vector<std::uint8_t> get_byte_array() const;
  std::vector<bool> get_bool_array() const;
  std::vector<std::int64_t> get_integer_array() const;
  std::vector<double> get_double_array() const;
  std::vector<std::string> get_string_array() const;

  Storage storage_;
};

template <class T>
T ParameterValue::get() const {
  using U = std::remove_cv_t<std::remove_reference_t<T>>;
  if constexpr (std::is_same_v<U, bool>) {
    return get_bool();
  } else if constexpr (std::is_same_v<U, std::int64_t>) {
    return get_integer();
  } else if constexpr (std::is_same_v<U, int>) {
    return get_int();
  } else if constexpr (std::is_same_v<U, double>) {
    return get_double();
  } else if constexpr (std::is_same_v<U, float>) {
    return static_cast<float>(get_double());
  } else if constexpr (std::is_same_v<U, std::string>) {
    return get_string();
  } else if constexpr (std::is_same_v<U, std::vector<std::uint8_t>>) {
    return get_byte_array();
  } else if constexpr (std::is_same_v<U, std::vector<bool>>) {
    return get_bool_array();
  } else if constexpr (std::is_same_v<U, std::vector<std::int64_t>>) {
    return get_integer_array();
  } else if constexpr (std::is_same_v<U, std::vector<double>>) {
    return get_double_array();
  } else if constexpr (std::is_same_v<U, std::vector<std::string>>) {
    return get_string_array();
  } else {
    static_assert(!std::is_same_v<U, U>, "ParameterValue::get<T>: unsupported type T");
  }
}

// Writes to_string() (so that test failures and logs show the value).
std::ostream& operator<<(std::ostream& out, const ParameterValue& value);

// Parses one YAML scalar or flow sequence with the typing ROS uses: "true" -> bool,
// "3" / "0x1F" -> integer, "3.0" / "1e-3" / ".inf" -> double, "[1, 2]" -> integer array,
// "abc" / "'3'" -> string, "!!binary AQID" -> byte array. Booleans follow the YAML 1.2 core
// schema (true/True/TRUE/false/False/FALSE); "yes", "on", "y" stay strings. "[]" is an empty
// string array. Throws ParameterYamlError (line/column within the text) for a null or empty
// value, a map, a nested or mixed sequence, or a YAML syntax error.
ParameterValue parse_parameter_value(const std::string& yaml_scalar_or_flow_seq);

// The same typing for an already parsed YAML node (scalar or sequence of scalars). Arrays must
// be homogeneous; integers mixed with doubles make a double array.
ParameterValue parameter_value_from_yaml(const YAML::Node& node);

}  // namespace gpipm
