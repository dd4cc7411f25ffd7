// libFuzzer target for the bag's schema-driven CDR decoder. The first byte picks the mode: below 0x80 it selects a
// root struct of a fixed schema covering every member kind and the rest is the payload; from 0x80 the rest is
// "IDL text, NUL, payload", decoded against the schema's first struct. The schema parser either parses or throws
// SchemaError, the decoder either decodes or throws CdrDecodeError, and reading the decoded tree back through its
// accessors stays in bounds; anything else (crash, sanitizer report, other exception) is a bug.
#include <cstdint>
#include <cstring>
#include <string_view>

#include "gpipm_bag/cdr_decoder.hpp"
#include "gpipm_bag/message_schema.hpp"

using gpipm::bag::DecodedValue;

namespace {

const char* const kSchema = R"idl(
module t {
  struct Field { string name; uint32 offset; };
  enum Mode { OFF, ON };
  @bit_bound(8) enum Small8 { A, B };
  typedef sequence<double, 4> Bounded;
  struct Small {
    int32 a;
    double b;
    sequence<Field> fields;
    sequence<octet> data;
    float f[2][2];
    Mode mode;
    boolean flag;
    sequence<string> names;
  };
  struct Wide { int8 i8; uint16 u16; int64 i64; uint64 u64; char c; string<8> s; Bounded d; Small8 e; };
  struct Empty { };
  struct Nested { sequence<Empty> empties; sequence<sequence<Field>> grid; Field table[2][3]; };
  @appendable struct Versioned { int32 x; sequence<Field> fs; };
  struct Holder { Versioned v; int32 after; };
  @mutable struct Mutable { int32 x; };
};
)idl";

const char* const kRoots[] = {"t::Small", "t::Wide", "t::Nested", "t::Holder", "t::Mutable", "t::Versioned"};

// Touches every value the way the exporters do, so out-of-bounds views show up under ASan.
void walk(const DecodedValue& v) {
  // As json_text does: reals through number_as_double only. number_as_int64 of an out-of-range float is undefined
  // behaviour (crashes/cdr_decoder/, see README); no caller does that, so it is left out here to fuzz on past it.
  const bool real = v.element == gpipm::bag::PrimitiveKind::float32 || v.element == gpipm::bag::PrimitiveKind::float64;
  for (std::size_t i = 0; i < v.count && v.kind == DecodedValue::Kind::numbers; ++i)
    (void)(real ? v.number_as_double(i) : static_cast<double>(v.number_as_int64(i) ^ v.number_as_uint64(i)));
  if (v.kind == DecodedValue::Kind::bytes && v.count > 0) (void)(v.data[0] + v.data[v.count - 1]);
  if (v.kind == DecodedValue::Kind::text && !v.text.empty()) (void)(v.text.front() + v.text.back());
  for (const auto& item : v.items) walk(item);
  for (const auto& field : v.fields) walk(field.value);
}

void decode(const gpipm::bag::StructDef& root, const std::uint8_t* data, std::size_t size) {
  gpipm::bag::CdrDecodeOptions options;
  options.max_empty_elements = 1u << 12;
  try {
    walk(gpipm::bag::decode_cdr(root, data, size, options));
  } catch (const gpipm::bag::CdrDecodeError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  if (data[0] < 0x80) {
    static const auto schema = gpipm::bag::MessageSchema::from_omgidl(kSchema);
    const char* root = kRoots[data[0] % (sizeof kRoots / sizeof kRoots[0])];
    decode(schema.root(root), data + 1, size - 1);
    return 0;
  }
  const auto* end = static_cast<const std::uint8_t*>(std::memchr(data + 1, 0, size - 1));
  const std::size_t text_size = (end == nullptr ? data + size : end) - (data + 1);
  const std::size_t payload_at = end == nullptr ? size : text_size + 2;
  try {
    const auto schema = gpipm::bag::MessageSchema::from_omgidl(
        std::string_view(reinterpret_cast<const char*>(data + 1), text_size));
    const auto structs = schema.structs();
    if (!structs.empty()) decode(*structs.front(), data + payload_at, size - payload_at);
  } catch (const gpipm::bag::SchemaError&) {
  }
  return 0;
}
