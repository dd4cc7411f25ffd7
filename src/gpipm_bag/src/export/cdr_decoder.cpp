#include "gpipm_bag/cdr_decoder.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "byte_order.hpp"

namespace gpipm::bag {

namespace {

using detail::host_is_little_endian;


template <class T>
T load(const std::uint8_t* p, bool swap) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

// XTypes primitives: in XCDR2 their sequences and arrays carry no DHEADER.
bool is_primitive(const TypeNode& t) { return t.kind == TypeNode::Kind::primitive; }

// Fewest bytes one serialized value can take (alignment ignored), to bound element counts.
std::size_t min_serialized_size(const TypeNode& t, int depth = 0) {
  if (depth > 32) return 0;
  switch (t.kind) {
    case TypeNode::Kind::primitive: return primitive_size(t.primitive);
    case TypeNode::Kind::string: return t.wide ? 4 : 5;  // length (and NUL)
    case TypeNode::Kind::sequence: return 4;
    case TypeNode::Kind::enumeration: return 1;
    case TypeNode::Kind::array: {
      std::size_t n = min_serialized_size(*t.element, depth + 1);
      for (const std::uint64_t d : t.dimensions) n = d > 0 && n > SIZE_MAX / d ? SIZE_MAX : n * d;
      return n;
    }
    case TypeNode::Kind::structure: {
      std::size_t n = 0;
      for (const MemberDef& m : t.structure->members) n += min_serialized_size(*m.type, depth + 1);
      return n;
    }
  }
  return 0;
}

constexpr int kMaxDepth = 100;

class Decoder {
 public:
  Decoder(const StructDef& root, const std::uint8_t* data, std::size_t size, const CdrDecodeOptions& options)
      : root_(root), begin_(data), pos_(data), end_(data + size), size_(size), options_(options) {}

  DecodedValue run() {
    if (size_ < 4) fail("payload of " + std::to_string(size_) + " bytes has no 4-byte encapsulation header");
    const unsigned id = static_cast<unsigned>(begin_[0]) << 8 | begin_[1];
    bool little = false;
    switch (id) {
      case 0x0000: break;
      case 0x0001: little = true; break;
      case 0x0006:
      case 0x0008: xcdr2_ = true; break;
      case 0x0007:
      case 0x0009: xcdr2_ = true, little = true; break;
      case 0x0002:
      case 0x0003:
      case 0x000a:
      case 0x000b: fail("parameter-list encapsulation " + hex(id) + " (mutable types) is not supported");
      default: fail("unknown encapsulation " + hex(id) + " (expected plain CDR or XCDR2)");
    }
    swap_ = little != host_is_little_endian();
    origin_ = begin_ + 4;
    pos_ = origin_;
    return structure(root_, 0);
  }

 private:
  struct PathElement {
    std::string_view name;
    std::int64_t index;  // -1: a member name
  };

  static std::string hex(unsigned id) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%04x", id);
    return buf;
  }

  std::string path() const {
    std::string p;
    for (const PathElement& e : path_) {
      if (e.index >= 0) p += "[" + std::to_string(e.index) + "]";
      else p += (p.empty() ? "" : ".") + std::string(e.name);
    }
    return p;
  }

  [[noreturn]] void fail(const std::string& what) const { fail_at(what, offset()); }
  [[noreturn]] void fail_at(const std::string& what, std::size_t at) const {
    const std::string p = path();
    throw CdrDecodeError(root_.name + (p.empty() ? "" : " " + p) + ": " + what, p, at);
  }
  std::size_t offset() const { return static_cast<std::size_t>(pos_ - begin_); }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - pos_); }
  std::string end_description() const {
    if (end_ == begin_ + size_) return "(" + std::to_string(size_) + " bytes)";
    return "(the enclosing DHEADER ends at offset " + std::to_string(end_ - begin_) + ")";
  }

  // Alignment counts from the first byte after the encapsulation header; XCDR2 caps it at 4.
  void align(std::size_t size) {
    const std::size_t a = xcdr2_ && size > 4 ? 4 : size;
    const std::size_t pad = (a - static_cast<std::size_t>(pos_ - origin_) % a) % a;
    pos_ += pad <= remaining() ? pad : remaining();
  }
  void need(std::size_t bytes, const std::string& what) const {
    if (bytes > remaining())
      fail(what + " at offset " + std::to_string(offset()) + " runs past the end " + end_description());
  }
  std::uint32_t u32(const char* what) {
    align(4);
    need(4, what);
    const auto v = load<std::uint32_t>(pos_, swap_);
    pos_ += 4;
    return v;
  }
  // XCDR2 delimiter: the byte count of what follows; returns where that ends.
  const std::uint8_t* dheader() {
    const std::size_t at = (align(4), offset());
    const std::uint32_t bytes = u32("DHEADER");
    if (bytes > remaining())
      fail_at("DHEADER of " + std::to_string(bytes) + " bytes at offset " + std::to_string(at) + " runs past the end " +
                  end_description(),
              at);
    return pos_ + bytes;
  }
  std::uint32_t element_count(const TypeNode& sequence) {
    const std::size_t at = (align(4), offset());
    const std::uint32_t n = u32("sequence length");
    if (sequence.bound != 0 && n > sequence.bound)
      fail_at("sequence length " + std::to_string(n) + " at offset " + std::to_string(at) + " exceeds its bound " +
                  std::to_string(sequence.bound),
              at);
    check_count(n, *sequence.element, at, "sequence length");
    return n;
  }
  void check_count(std::uint64_t n, const TypeNode& element, std::size_t at, const char* what) {
    const std::size_t min = min_serialized_size(element);
    if (min == 0) {
      if (n > options_.max_empty_elements)
        fail_at(std::string(what) + " " + std::to_string(n) + " at offset " + std::to_string(at) +
                    " of zero-size elements exceeds the limit of " + std::to_string(options_.max_empty_elements),
                at);
    } else if (n > remaining() / min) {
      fail_at(std::string(what) + " " + std::to_string(n) + " at offset " + std::to_string(at) + " (" +
                  element.spelling() + " elements of at least " + std::to_string(min) + " bytes) runs past the end " +
                  end_description(),
              at);
    }
  }

  DecodedValue structure(const StructDef& s, int depth) {
    if (depth > kMaxDepth) fail("nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    if (s.extensibility == Extensibility::mutable_type)
      fail("struct " + s.name + " is @mutable; its member-header encoding is not supported");
    const std::uint8_t* saved_end = end_;
    const bool delimited = xcdr2_ && s.extensibility == Extensibility::appendable;
    if (delimited) end_ = dheader();
    DecodedValue v;
    v.kind = DecodedValue::Kind::structure;
    v.fields.reserve(s.members.size());
    for (const MemberDef& m : s.members) {
      path_.push_back(PathElement{m.name, -1});
      if (m.optional) fail("@optional members are not supported");
      v.fields.push_back(DecodedValue::Field{m.name, value(*m.type, depth + 1)});
      path_.pop_back();
    }
    if (delimited) {
      pos_ = end_;  // members a newer version appended are skipped
      end_ = saved_end;
    }
    return v;
  }

  DecodedValue value(const TypeNode& t, int depth) {
    switch (t.kind) {
      case TypeNode::Kind::primitive: return primitive(t.primitive);
      case TypeNode::Kind::string: return string(t);
      case TypeNode::Kind::enumeration: return enumeration(*t.enumeration);
      case TypeNode::Kind::structure: return structure(*t.structure, depth);
      case TypeNode::Kind::sequence: return sequence(t, depth);
      case TypeNode::Kind::array: return array(t, depth);
    }
    fail("unknown type node");
  }

  DecodedValue primitive(PrimitiveKind kind) {
    const std::size_t size = primitive_size(kind);
    align(size);
    need(size, primitive_name(kind));
    DecodedValue v;
    const std::uint8_t* p = pos_;
    switch (kind) {
      case PrimitiveKind::boolean:
        if (*p > 1) fail("boolean at offset " + std::to_string(offset()) + " holds " + std::to_string(*p));
        v.kind = DecodedValue::Kind::boolean;
        v.boolean = *p == 1;
        break;
      case PrimitiveKind::char8:
        v.kind = DecodedValue::Kind::text;
        v.text = std::string_view(reinterpret_cast<const char*>(p), 1);
        break;
      case PrimitiveKind::octet:
      case PrimitiveKind::uint8: v.kind = DecodedValue::Kind::unsigned_integer, v.unsigned_integer = *p; break;
      case PrimitiveKind::int8:
        v.kind = DecodedValue::Kind::signed_integer, v.signed_integer = static_cast<std::int8_t>(*p);
        break;
      case PrimitiveKind::int16:
        v.kind = DecodedValue::Kind::signed_integer, v.signed_integer = load<std::int16_t>(p, swap_);
        break;
      case PrimitiveKind::uint16:
        v.kind = DecodedValue::Kind::unsigned_integer, v.unsigned_integer = load<std::uint16_t>(p, swap_);
        break;
      case PrimitiveKind::int32:
        v.kind = DecodedValue::Kind::signed_integer, v.signed_integer = load<std::int32_t>(p, swap_);
        break;
      case PrimitiveKind::uint32:
        v.kind = DecodedValue::Kind::unsigned_integer, v.unsigned_integer = load<std::uint32_t>(p, swap_);
        break;
      case PrimitiveKind::int64:
        v.kind = DecodedValue::Kind::signed_integer, v.signed_integer = load<std::int64_t>(p, swap_);
        break;
      case PrimitiveKind::uint64:
        v.kind = DecodedValue::Kind::unsigned_integer, v.unsigned_integer = load<std::uint64_t>(p, swap_);
        break;
      case PrimitiveKind::float32:
        v.kind = DecodedValue::Kind::real, v.real = load<float>(p, swap_), v.is_float32 = true;
        break;
      case PrimitiveKind::float64: v.kind = DecodedValue::Kind::real, v.real = load<double>(p, swap_); break;
    }
    pos_ += size;
    return v;
  }

  // rmw_cyclonedds's wstring (Serialization.cpp, Humble and Jazzy): in plain CDR a count of UTF-16 code units and
  // each unit widened to a 4-byte wchar_t; in XCDR2 a byte count and the 2-byte units. Shown as UTF-8.
  DecodedValue wide_string(const TypeNode& t) {
    const std::size_t at = (align(4), offset());
    const std::uint32_t n = u32("wstring length");
    const std::size_t unit = xcdr2_ ? 2 : 4;
    if (xcdr2_ && n % 2 != 0)
      fail_at("wstring of " + std::to_string(n) + " bytes at offset " + std::to_string(at) + " is not whole UTF-16 units",
              at);
    const std::uint32_t count = xcdr2_ ? n / 2 : n;
    if (static_cast<std::uint64_t>(count) * unit > remaining())
      fail_at("wstring of " + std::to_string(count) + " code units at offset " + std::to_string(at) +
                  " runs past the end " + end_description(),
              at);
    if (t.bound != 0 && count > t.bound)
      fail_at("wstring of " + std::to_string(count) + " code units at offset " + std::to_string(at) +
                  " exceeds its bound " + std::to_string(t.bound),
              at);
    std::vector<std::uint32_t> units(count);
    for (std::uint32_t i = 0; i < count; ++i)
      units[i] = unit == 2 ? load<std::uint16_t>(pos_ + 2 * i, swap_) : load<std::uint32_t>(pos_ + 4 * i, swap_);
    pos_ += unit * count;
    const std::uint32_t n_units = count;
    auto utf8 = std::make_shared<std::string>();
    for (std::uint32_t i = 0; i < n_units; ++i) {
      std::uint32_t c = units[i];
      if (c >= 0xD800 && c < 0xDC00 && i + 1 < n_units && units[i + 1] >= 0xDC00 && units[i + 1] < 0xE000)
        c = 0x10000 + ((c - 0xD800) << 10) + (units[++i] - 0xDC00);
      else if ((c >= 0xD800 && c < 0xE000) || c > 0x10FFFF)
        c = 0xFFFD;  // a lone surrogate, or no character at all
      if (c < 0x80) {
        *utf8 += static_cast<char>(c);
      } else if (c < 0x800) {
        *utf8 += static_cast<char>(0xC0 | (c >> 6));
        *utf8 += static_cast<char>(0x80 | (c & 0x3F));
      } else if (c < 0x10000) {
        *utf8 += static_cast<char>(0xE0 | (c >> 12));
        *utf8 += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        *utf8 += static_cast<char>(0x80 | (c & 0x3F));
      } else {
        *utf8 += static_cast<char>(0xF0 | (c >> 18));
        *utf8 += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        *utf8 += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        *utf8 += static_cast<char>(0x80 | (c & 0x3F));
      }
    }
    DecodedValue v;
    v.kind = DecodedValue::Kind::text;
    v.storage = utf8;
    v.text = *utf8;
    return v;
  }

  DecodedValue string(const TypeNode& t) {
    if (t.wide) return wide_string(t);
    const std::size_t at = (align(4), offset());
    const std::uint32_t n = u32("string length");
    if (n > remaining())
      fail_at("string length " + std::to_string(n) + " at offset " + std::to_string(at) + " runs past the end " +
                  end_description(),
              at);
    if (n == 0) fail_at("string length 0 at offset " + std::to_string(at) + " (CDR strings count their NUL)", at);
    if (pos_[n - 1] != 0)
      fail_at("string of " + std::to_string(n) + " bytes at offset " + std::to_string(at) + " is not NUL-terminated",
              at);
    if (t.bound != 0 && n - 1 > t.bound)
      fail_at("string of " + std::to_string(n - 1) + " characters at offset " + std::to_string(at) +
                  " exceeds its bound " + std::to_string(t.bound),
              at);
    DecodedValue v;
    v.kind = DecodedValue::Kind::text;
    v.text = std::string_view(reinterpret_cast<const char*>(pos_), n - 1);
    pos_ += n;
    return v;
  }

  DecodedValue enumeration(const EnumDef& e) {
    // XCDR1 always holds enums in 4 bytes; XCDR2 in the fewest that hold @bit_bound bits.
    const std::size_t size = !xcdr2_ || e.bit_bound > 16 ? 4 : e.bit_bound > 8 ? 2 : 1;
    align(size);
    need(size, "enum " + e.name);
    std::int64_t value = 0;
    if (size == 4) value = load<std::int32_t>(pos_, swap_);
    else if (size == 2) value = load<std::uint16_t>(pos_, swap_);
    else value = *pos_;
    pos_ += size;
    DecodedValue v;
    v.kind = DecodedValue::Kind::enumerator;
    v.signed_integer = value;
    if (const std::string* name = e.name_of(value)) v.text = *name;
    return v;
  }

  // `count` primitives as one block (booleans are checked to be 0 or 1).
  DecodedValue primitive_block(PrimitiveKind kind, std::size_t count) {
    const std::size_t size = primitive_size(kind);
    DecodedValue v;
    v.kind = kind == PrimitiveKind::octet || kind == PrimitiveKind::uint8 ? DecodedValue::Kind::bytes
                                                                         : DecodedValue::Kind::numbers;
    v.element = kind;
    v.swap_bytes = swap_ && size > 1;
    v.count = count;
    // As Cyclone writes them: an empty block is not aligned.
    if (count == 0) {
      v.data = pos_;
      return v;
    }
    align(size);
    need(count * size, std::to_string(count) + " " + primitive_name(kind) + " values");
    v.data = pos_;
    if (kind == PrimitiveKind::boolean)
      for (std::size_t i = 0; i < count; ++i)
        if (pos_[i] > 1) fail("boolean at offset " + std::to_string(offset() + i) + " holds " + std::to_string(pos_[i]));
    pos_ += count * size;
    return v;
  }

  DecodedValue sequence(const TypeNode& t, int depth) {
    const TypeNode& element = *t.element;
    const std::uint8_t* saved_end = end_;
    const bool delimited = xcdr2_ && !is_primitive(element);
    if (delimited) end_ = dheader();
    const std::uint32_t n = element_count(t);
    DecodedValue v;
    if (is_primitive(element)) {
      v = primitive_block(element.primitive, n);
    } else {
      v.kind = DecodedValue::Kind::list;
      v.items.reserve(n);
      for (std::uint32_t i = 0; i < n; ++i) {
        path_.push_back(PathElement{{}, static_cast<std::int64_t>(i)});
        v.items.push_back(value(element, depth + 1));
        path_.pop_back();
      }
    }
    if (delimited) {
      pos_ = end_;
      end_ = saved_end;
    }
    return v;
  }

  DecodedValue array(const TypeNode& t, int depth) {
    const TypeNode& element = *t.element;
    std::uint64_t total = 1;
    for (const std::uint64_t d : t.dimensions) {
      if (total > std::numeric_limits<std::uint32_t>::max() / d) fail("array of more than 2^32 elements");
      total *= d;
    }
    const std::uint8_t* saved_end = end_;
    const bool delimited = xcdr2_ && !is_primitive(element);
    if (delimited) end_ = dheader();
    check_count(total, element, offset(), "array of");
    DecodedValue v;
    if (is_primitive(element)) {
      const DecodedValue block = primitive_block(element.primitive, static_cast<std::size_t>(total));
      v = shape_block(block, t.dimensions, 0, 0);
    } else {
      std::vector<DecodedValue> flat;
      flat.reserve(static_cast<std::size_t>(total));
      for (std::uint64_t i = 0; i < total; ++i) {
        path_.push_back(PathElement{{}, static_cast<std::int64_t>(i)});
        flat.push_back(value(element, depth + 1));
        path_.pop_back();
      }
      std::size_t next = 0;
      v = shape_list(flat, t.dimensions, 0, next);
    }
    if (delimited) {
      pos_ = end_;
      end_ = saved_end;
    }
    return v;
  }

  // Nested lists, one level per outer dimension; the innermost dimension is a slice of the block.
  static DecodedValue shape_block(const DecodedValue& block, const std::vector<std::uint64_t>& dims, std::size_t level,
                                  std::size_t first) {
    if (level + 1 == dims.size()) {
      DecodedValue slice = block;
      slice.data = block.data + first * primitive_size(block.element);
      slice.count = static_cast<std::size_t>(dims[level]);
      return slice;
    }
    std::size_t stride = 1;
    for (std::size_t k = level + 1; k < dims.size(); ++k) stride *= static_cast<std::size_t>(dims[k]);
    DecodedValue v;
    v.kind = DecodedValue::Kind::list;
    for (std::uint64_t i = 0; i < dims[level]; ++i)
      v.items.push_back(shape_block(block, dims, level + 1, first + static_cast<std::size_t>(i) * stride));
    return v;
  }
  static DecodedValue shape_list(std::vector<DecodedValue>& flat, const std::vector<std::uint64_t>& dims,
                                 std::size_t level, std::size_t& next) {
    DecodedValue v;
    v.kind = DecodedValue::Kind::list;
    for (std::uint64_t i = 0; i < dims[level]; ++i)
      v.items.push_back(level + 1 == dims.size() ? std::move(flat[next++]) : shape_list(flat, dims, level + 1, next));
    return v;
  }

  const StructDef& root_;
  const std::uint8_t* begin_;
  const std::uint8_t* origin_ = nullptr;
  const std::uint8_t* pos_;
  const std::uint8_t* end_;
  std::size_t size_;
  const CdrDecodeOptions& options_;
  bool swap_ = false;
  bool xcdr2_ = false;
  std::vector<PathElement> path_;
};

}  // namespace

const DecodedValue* DecodedValue::field(std::string_view name) const {
  for (const Field& f : fields)
    if (f.name == name) return &f.value;
  return nullptr;
}

double DecodedValue::number_as_double(std::size_t i) const {
  const std::uint8_t* p = data + i * primitive_size(element);
  switch (element) {
    case PrimitiveKind::float32: return load<float>(p, swap_bytes);
    case PrimitiveKind::float64: return load<double>(p, swap_bytes);
    case PrimitiveKind::int8:
    case PrimitiveKind::int16:
    case PrimitiveKind::int32:
    case PrimitiveKind::int64: return static_cast<double>(number_as_int64(i));
    default: return static_cast<double>(number_as_uint64(i));
  }
}

namespace {

// A real as an integer type: NaN is 0, values beyond the type's range are its end (a plain cast is undefined
// there, and recorded floats may be anything).
template <class Int>
Int saturated(double x) {
  if (std::isnan(x)) return 0;
  if (x <= static_cast<double>(std::numeric_limits<Int>::lowest())) return std::numeric_limits<Int>::lowest();
  if (x >= static_cast<double>(std::numeric_limits<Int>::max())) return std::numeric_limits<Int>::max();
  return static_cast<Int>(x);
}

}  // namespace

std::int64_t DecodedValue::number_as_int64(std::size_t i) const {
  const std::uint8_t* p = data + i * primitive_size(element);
  switch (element) {
    case PrimitiveKind::int8: return static_cast<std::int8_t>(*p);
    case PrimitiveKind::int16: return load<std::int16_t>(p, swap_bytes);
    case PrimitiveKind::int32: return load<std::int32_t>(p, swap_bytes);
    case PrimitiveKind::int64: return load<std::int64_t>(p, swap_bytes);
    case PrimitiveKind::float32:
    case PrimitiveKind::float64: return saturated<std::int64_t>(number_as_double(i));
    default: return static_cast<std::int64_t>(number_as_uint64(i));
  }
}

std::uint64_t DecodedValue::number_as_uint64(std::size_t i) const {
  const std::uint8_t* p = data + i * primitive_size(element);
  switch (element) {
    case PrimitiveKind::boolean:
    case PrimitiveKind::octet:
    case PrimitiveKind::char8:
    case PrimitiveKind::uint8: return *p;
    case PrimitiveKind::uint16: return load<std::uint16_t>(p, swap_bytes);
    case PrimitiveKind::uint32: return load<std::uint32_t>(p, swap_bytes);
    case PrimitiveKind::uint64: return load<std::uint64_t>(p, swap_bytes);
    case PrimitiveKind::float32:
    case PrimitiveKind::float64: return saturated<std::uint64_t>(number_as_double(i));
    default: return static_cast<std::uint64_t>(number_as_int64(i));
  }
}

double DecodedValue::as_double() const {
  switch (kind) {
    case Kind::boolean: return boolean ? 1.0 : 0.0;
    case Kind::signed_integer:
    case Kind::enumerator: return static_cast<double>(signed_integer);
    case Kind::unsigned_integer: return static_cast<double>(unsigned_integer);
    case Kind::real: return real;
    default: return 0.0;
  }
}

std::int64_t DecodedValue::as_int64() const {
  switch (kind) {
    case Kind::boolean: return boolean ? 1 : 0;
    case Kind::signed_integer:
    case Kind::enumerator: return signed_integer;
    case Kind::unsigned_integer: return static_cast<std::int64_t>(unsigned_integer);
    case Kind::real: return saturated<std::int64_t>(real);
    default: return 0;
  }
}

std::uint64_t DecodedValue::as_uint64() const {
  switch (kind) {
    case Kind::signed_integer:
    case Kind::enumerator: return static_cast<std::uint64_t>(signed_integer);
    case Kind::unsigned_integer: return unsigned_integer;
    default: return static_cast<std::uint64_t>(as_int64());
  }
}

DecodedValue decode_cdr(const StructDef& root, const std::uint8_t* data, std::size_t size,
                        const CdrDecodeOptions& options) {
  return Decoder(root, data, size, options).run();
}

}  // namespace gpipm::bag
