#pragma once

// Decodes one CDR payload (4-byte encapsulation header first, as DDS carries it and MCAP stores it)
// against an omgidl type model into a small value tree, without compile-time knowledge of the
// type. Reads plain CDR (XCDR1, 0x0000 big / 0x0001 little endian) and XCDR2 of final (0x0006 /
// 0x0007) and appendable (0x0008 / 0x0009) types; mutable types (parameter lists, EMHEADERs) are
// refused with a CdrDecodeError. Every length is checked against the bytes that remain; errors
// name the member path and the byte offset.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gpipm_bag/message_schema.hpp"

namespace gpipm::bag {

class CdrDecodeError : public std::runtime_error {
 public:
  CdrDecodeError(const std::string& message, std::string path, std::size_t offset)
      : std::runtime_error(message), path_(std::move(path)), offset_(offset) {}
  // "fields[2].name" ("" for the encapsulation header).
  const std::string& path() const { return path_; }
  // From the first byte of the payload (the encapsulation header counts).
  std::size_t offset() const { return offset_; }

 private:
  std::string path_;
  std::size_t offset_;
};

// One decoded value. Strings, byte blocks and number blocks point into the payload and the
// schema: a DecodedValue is valid only while both live.
struct DecodedValue {
  enum class Kind : std::uint8_t {
    boolean,
    signed_integer,
    unsigned_integer,
    real,
    text,        // string or char
    enumerator,  // `text` is the enumerator's name (empty if the value is not one), `signed_integer` its value
    bytes,       // sequence or array of octet / uint8: `data`, `count`
    numbers,     // sequence or (innermost dimension of an) array of another primitive: `data`, `count`, `element`
    list,        // `items`: sequences of non-primitives, outer array dimensions
    structure,   // `fields`, in member order
  };
  struct Field;

  Kind kind = Kind::structure;
  bool boolean = false;
  std::int64_t signed_integer = 0;
  std::uint64_t unsigned_integer = 0;
  double real = 0.0;
  std::string_view text;  // into the payload, or into `storage` (a wstring, converted to UTF-8)
  std::shared_ptr<const std::string> storage;
  const std::uint8_t* data = nullptr;
  std::size_t count = 0;
  PrimitiveKind element = PrimitiveKind::octet;
  bool swap_bytes = false;  // numbers: stored in the other byte order than the host's
  bool is_float32 = false;  // real: came from a float (printed with float precision)
  std::vector<DecodedValue> items;
  std::vector<Field> fields;

  // The member with that name (structure), or nullptr.
  const DecodedValue* field(std::string_view name) const;
  // Element i of a numbers / bytes block in host byte order. A real read as an integer saturates (NaN: 0).
  double number_as_double(std::size_t i) const;
  std::int64_t number_as_int64(std::size_t i) const;
  std::uint64_t number_as_uint64(std::size_t i) const;
  // Any scalar (boolean, integer, real, enumerator value) as a double / integer.
  double as_double() const;
  std::int64_t as_int64() const;
  std::uint64_t as_uint64() const;
};

struct DecodedValue::Field {
  std::string_view name;  // the member's name in the schema
  DecodedValue value;
};

struct CdrDecodeOptions {
  // Sequences of zero-size elements (empty structs) cannot be bounded by the payload size.
  std::uint32_t max_empty_elements = 1u << 20;
};

// Decodes `data[0, size)` as one sample of `root`. Throws CdrDecodeError.
DecodedValue decode_cdr(const StructDef& root, const std::uint8_t* data, std::size_t size,
                        const CdrDecodeOptions& options = {});

}  // namespace gpipm::bag
