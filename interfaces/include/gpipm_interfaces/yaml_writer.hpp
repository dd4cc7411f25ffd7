#ifndef GPIPM_INTERFACES__YAML_WRITER_HPP_
#define GPIPM_INTERFACES__YAML_WRITER_HPP_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gpipm_interfaces/yaml_options.hpp"

namespace gpipm_interfaces {

// Emits the block-style YAML that the generated write_yaml() functions describe: nested
// structs as indented mappings, sequences of structs as "- " items, sequences and arrays of
// scalars in flow style ("[1, 2, 3]"), each truncated after options.max_array_elements with a
// "... (N more)" entry.
class YamlWriter {
 public:
  explicit YamlWriter(const YamlOptions& options);

  const YamlOptions& options() const noexcept { return options_; }

  // "key: value"
  template <class T>
  void scalar(std::string_view key, const T& value) {
    start_line();
    append_key(key);
    out_ += ' ';
    append_scalar(out_, value);
    out_ += '\n';
  }

  // "key: [a, b, c]" for std::vector / std::array of scalars or strings.
  template <class Container>
  void flow_sequence(std::string_view key, const Container& values) {
    using Element = typename Container::value_type;
    start_line();
    append_key(key);
    out_ += " [";
    const std::size_t shown = shown_count(values.size());
    std::size_t index = 0;
    for (auto it = values.begin(); index < shown; ++it, ++index) {
      if (index > 0) {
        out_ += ", ";
      }
      append_scalar(out_, static_cast<const Element&>(*it));
    }
    if (shown < values.size()) {
      out_ += shown > 0 ? ", " : "";
      append_more(values.size() - shown);
    }
    out_ += "]\n";
  }

  // "key:" followed by the nested struct's members, one level deeper.
  void begin_map(std::string_view key);
  void end_map();

  // "key:" (or "key: []" when empty) for a sequence of structs; returns how many items to
  // write, each between begin_item() and end_item(), then call end_sequence().
  std::size_t begin_sequence(std::string_view key, std::size_t size);
  void begin_item();
  void end_item();
  void end_sequence(std::size_t size, std::size_t shown);

  // The text so far; the writer is empty afterwards.
  std::string take();

  // Scalar spellings, also usable on their own.
  static void append_scalar(std::string& out, bool value);
  static void append_scalar(std::string& out, int8_t value);
  static void append_scalar(std::string& out, uint8_t value);
  static void append_scalar(std::string& out, int16_t value);
  static void append_scalar(std::string& out, uint16_t value);
  static void append_scalar(std::string& out, int32_t value);
  static void append_scalar(std::string& out, uint32_t value);
  static void append_scalar(std::string& out, int64_t value);
  static void append_scalar(std::string& out, uint64_t value);
  static void append_scalar(std::string& out, float value);
  static void append_scalar(std::string& out, double value);
  // Plain when unambiguous, otherwise double-quoted with escapes.
  static void append_scalar(std::string& out, std::string_view value);
  static void append_scalar(std::string& out, const std::string& value) {
    append_scalar(out, std::string_view(value));
  }

 private:
  std::size_t shown_count(std::size_t size) const noexcept;
  void start_line();
  void append_key(std::string_view key);
  void append_more(std::size_t hidden);

  YamlOptions options_;
  std::string out_;
  std::size_t column_ = 0;     // indentation of the current mapping
  bool item_pending_ = false;  // next line starts a sequence item ("- ")
};

}  // namespace gpipm_interfaces

#endif  // GPIPM_INTERFACES__YAML_WRITER_HPP_
