#include "json_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace gpipm::bag::detail {

std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= data[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string shortest_number_text(double value, bool is_float32) {
  char buf[40];
  const auto r = is_float32 ? std::to_chars(buf, buf + sizeof buf, static_cast<float>(value))
                            : std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

namespace {

// NaN and infinities are null. A float32 is written as its own shortest decimal (0.1, not 0.10000000149011612):
// the double nearest that decimal, which nlohmann then writes as the same digits.
Json real(double value, bool is_float32) {
  if (!std::isfinite(value)) return nullptr;
  return is_float32 ? std::strtod(shortest_number_text(value, true).c_str(), nullptr) : value;
}

Json block_element(const DecodedValue& v, std::size_t i) {
  switch (v.element) {
    case PrimitiveKind::boolean: return v.data[i] != 0;
    case PrimitiveKind::char8: return std::string(1, static_cast<char>(v.data[i]));
    case PrimitiveKind::float32:
    case PrimitiveKind::float64: return real(v.number_as_double(i), v.element == PrimitiveKind::float32);
    case PrimitiveKind::int8:
    case PrimitiveKind::int16:
    case PrimitiveKind::int32:
    case PrimitiveKind::int64: return v.number_as_int64(i);
    default: return v.number_as_uint64(i);
  }
}

Json bytes(const DecodedValue& v, const JsonOptions& options) {
  if (!options.full_bytes && v.count > options.byte_summary_limit)
    return Json{{"bytes", v.count}, {"fnv1a", fmt::format("{:016x}", fnv1a64(v.data, v.count))}};
  Json out = Json::array();
  out.get_ref<Json::array_t&>().reserve(v.count);  // --full-bytes of a point cloud: millions
  for (std::size_t i = 0; i < v.count; ++i) out.push_back(static_cast<unsigned>(v.data[i]));
  return out;
}

}  // namespace

Json to_json(const DecodedValue& v, const JsonOptions& options) {
  using Kind = DecodedValue::Kind;
  Json out = Json::array();
  switch (v.kind) {
    case Kind::boolean: return v.boolean;
    case Kind::signed_integer: return v.signed_integer;
    case Kind::unsigned_integer: return v.unsigned_integer;
    case Kind::real: return real(v.real, v.is_float32);
    case Kind::text: return std::string(v.text);
    case Kind::enumerator:  // a value the enum does not name is its number
      return v.text.empty() ? Json(v.signed_integer) : Json(std::string(v.text));
    case Kind::bytes: return bytes(v, options);
    case Kind::numbers:
      out.get_ref<Json::array_t&>().reserve(v.count);
      for (std::size_t i = 0; i < v.count; ++i) out.push_back(block_element(v, i));
      return out;
    case Kind::list:
      for (const DecodedValue& item : v.items) out.push_back(to_json(item, options));
      return out;
    case Kind::structure:
      out = Json::object();
      for (const DecodedValue::Field& f : v.fields) out[std::string(f.name)] = to_json(f.value, options);
      return out;
  }
  return nullptr;
}

std::string json_line(const Json& json) {
  return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace gpipm::bag::detail
