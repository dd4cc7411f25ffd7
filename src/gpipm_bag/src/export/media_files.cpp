#include "media_files.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "gpipm_viz/png_file.hpp"

#include "byte_order.hpp"

namespace gpipm::bag::detail {

namespace {


const DecodedValue& member(const DecodedValue& msg, const char* name, const char* type) {
  const DecodedValue* v = msg.field(name);
  if (v == nullptr) throw std::runtime_error(std::string(type) + " has no member '" + name + "'");
  return *v;
}

std::uint64_t unsigned_member(const DecodedValue& msg, const char* name, const char* type) {
  const DecodedValue& v = member(msg, name, type);
  if (v.kind != DecodedValue::Kind::unsigned_integer && v.kind != DecodedValue::Kind::signed_integer &&
      v.kind != DecodedValue::Kind::boolean)
    throw std::runtime_error(std::string(type) + " member '" + name + "' is not an integer");
  return v.as_uint64();
}

const DecodedValue& bytes_member(const DecodedValue& msg, const char* name, const char* type) {
  const DecodedValue& v = member(msg, name, type);
  if (v.kind != DecodedValue::Kind::bytes)
    throw std::runtime_error(std::string(type) + " member '" + name + "' is not a sequence of octets");
  return v;
}

struct PcdField {
  std::string name;
  std::uint64_t offset;
  std::size_t size;
  char type;
  std::uint64_t count;
};

void write_file(const std::string& path, const std::string& header, const std::vector<std::uint8_t>& body) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  bool ok = std::fwrite(header.data(), 1, header.size(), f) == header.size();
  if (!body.empty()) ok = ok && std::fwrite(body.data(), 1, body.size(), f) == body.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

}  // namespace

std::size_t write_point_cloud_pcd(const DecodedValue& cloud, const std::string& path) {
  const char* type = "PointCloud2";
  const std::uint64_t width = unsigned_member(cloud, "width", type);
  const std::uint64_t height = unsigned_member(cloud, "height", type);
  const std::uint64_t point_step = unsigned_member(cloud, "point_step", type);
  const std::uint64_t row_step = unsigned_member(cloud, "row_step", type);
  const bool big_endian = unsigned_member(cloud, "is_bigendian", type) != 0;
  const DecodedValue& data = bytes_member(cloud, "data", type);
  const DecodedValue& fields = member(cloud, "fields", type);
  if (fields.kind != DecodedValue::Kind::list) throw std::runtime_error("PointCloud2 member 'fields' is not a sequence");

  std::vector<PcdField> out_fields;
  for (std::size_t i = 0; i < fields.items.size(); ++i) {
    const DecodedValue& f = fields.items[i];
    const std::string where = "PointCloud2 fields[" + std::to_string(i) + "]";
    const DecodedValue* name = f.field("name");
    if (name == nullptr || name->kind != DecodedValue::Kind::text) throw std::runtime_error(where + " has no name");
    PcdField pf;
    pf.name = std::string(name->text);
    for (char& c : pf.name)
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
    pf.offset = unsigned_member(f, "offset", where.c_str());
    pf.count = unsigned_member(f, "count", where.c_str());
    const std::uint64_t datatype = unsigned_member(f, "datatype", where.c_str());
    static const struct {
      std::size_t size;
      char type;
    } kinds[] = {{0, '?'}, {1, 'I'}, {1, 'U'}, {2, 'I'}, {2, 'U'}, {4, 'I'}, {4, 'U'}, {4, 'F'}, {8, 'F'}};
    if (datatype < 1 || datatype > 8)
      throw std::runtime_error(where + " ('" + pf.name + "') has datatype " + std::to_string(datatype) +
                               " (expected 1..8, INT8..FLOAT64)");
    pf.size = kinds[datatype].size;
    pf.type = kinds[datatype].type;
    if (pf.count == 0) continue;  // occupies no bytes; PCD has no way to say COUNT 0
    if (pf.offset + pf.size * pf.count > point_step)
      throw std::runtime_error(where + " ('" + pf.name + "') at offset " + std::to_string(pf.offset) + " with " +
                               std::to_string(pf.count) + " x " + std::to_string(pf.size) +
                               " bytes does not fit in point_step " + std::to_string(point_step));
    out_fields.push_back(std::move(pf));
  }
  if (out_fields.empty()) throw std::runtime_error("PointCloud2 has no fields to write to " + path);
  if (width > 0 && row_step < width * point_step)
    throw std::runtime_error("PointCloud2 row_step " + std::to_string(row_step) + " is less than width " +
                             std::to_string(width) + " x point_step " + std::to_string(point_step));
  if (height > 0 && width > 0 && data.count < row_step * (height - 1) + width * point_step)
    throw std::runtime_error("PointCloud2 data holds " + std::to_string(data.count) + " bytes, less than the " +
                             std::to_string(row_step * height) + " that height " + std::to_string(height) +
                             " x row_step " + std::to_string(row_step) + " need");

  std::string header = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS";
  std::string sizes = "SIZE", types = "TYPE", counts = "COUNT";
  std::size_t packed_step = 0;
  for (const PcdField& f : out_fields) {
    header += " " + f.name;
    sizes += " " + std::to_string(f.size);
    types += std::string(" ") + f.type;
    counts += " " + std::to_string(f.count);
    packed_step += f.size * f.count;
  }
  const std::uint64_t points = width * height;
  header += "\n" + sizes + "\n" + types + "\n" + counts + "\nWIDTH " + std::to_string(width) + "\nHEIGHT " +
            std::to_string(height) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA binary\n";

  // PCD binary data is the fields packed point after point, in host (little-endian) byte order.
  const bool swap = big_endian == host_is_little_endian();
  std::vector<std::uint8_t> body(static_cast<std::size_t>(points) * packed_step);
  std::uint8_t* out = body.data();
  for (std::uint64_t row = 0; row < height; ++row) {
    for (std::uint64_t col = 0; col < width; ++col) {
      const std::uint8_t* point = data.data + row * row_step + col * point_step;
      for (const PcdField& f : out_fields) {
        const std::size_t bytes = f.size * f.count;
        std::memcpy(out, point + f.offset, bytes);
        if (swap && f.size > 1)
          for (std::size_t e = 0; e < f.count; ++e)
            for (std::size_t k = 0; k < f.size / 2; ++k) std::swap(out[e * f.size + k], out[e * f.size + f.size - 1 - k]);
        out += bytes;
      }
    }
  }
  write_file(path, header, body);
  return static_cast<std::size_t>(points);
}

namespace {

enum class Convert { copy, swap_red_blue, mono16, depth_float };

// A 16-bit sample of the message (its byte order given by is_bigendian) in the host's order.
std::uint16_t sample16(const std::uint8_t* p, bool big_endian) {
  return static_cast<std::uint16_t>(big_endian ? p[0] << 8 | p[1] : p[1] << 8 | p[0]);
}

// A 32FC1 depth in metres as 16-bit millimetres (0: no depth, or beyond 65.535 m).
std::uint16_t depth_mm(const std::uint8_t* p, bool big_endian) {
  std::uint8_t b[4];
  std::memcpy(b, p, 4);
  if (big_endian == host_is_little_endian()) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
  float metres = 0;
  std::memcpy(&metres, b, 4);
  const double mm = std::isfinite(metres) && metres > 0 ? std::round(static_cast<double>(metres) * 1000.0) : 0.0;
  return mm > 65535.0 ? 0 : static_cast<std::uint16_t>(mm);
}

// `in` (one CV_8U channel per source byte) as the picture OpenCV writes: BGR(A), 8-bit grey or 16-bit grey.
cv::Mat picture_of(const cv::Mat& in, Convert convert, bool big_endian) {
  cv::Mat out;
  switch (convert) {
    case Convert::copy: return in;
    case Convert::swap_red_blue:
      cv::cvtColor(in, out, in.channels() == 4 ? cv::COLOR_RGBA2BGRA : cv::COLOR_RGB2BGR);
      return out;
    case Convert::mono16:
    case Convert::depth_float: break;
  }
  out.create(in.rows, in.cols / (convert == Convert::mono16 ? 2 : 4), CV_16UC1);
  for (int y = 0; y < out.rows; ++y) {
    const std::uint8_t* row = in.ptr<std::uint8_t>(y);
    for (int x = 0; x < out.cols; ++x)
      out.at<std::uint16_t>(y, x) = convert == Convert::mono16 ? sample16(row + 2 * x, big_endian) : depth_mm(row + 4 * x, big_endian);
  }
  return out;
}

}  // namespace

void write_image_png(const DecodedValue& image, const std::string& path) {
  const char* type = "Image";
  const std::uint64_t width = unsigned_member(image, "width", type);
  const std::uint64_t height = unsigned_member(image, "height", type);
  const std::uint64_t step = unsigned_member(image, "step", type);
  const bool big_endian = unsigned_member(image, "is_bigendian", type) != 0;
  const DecodedValue& data = bytes_member(image, "data", type);
  const DecodedValue& encoding_value = member(image, "encoding", type);
  if (encoding_value.kind != DecodedValue::Kind::text) throw std::runtime_error("Image member 'encoding' is not a string");
  const std::string encoding(encoding_value.text);

  std::size_t in_pixel = 0;  // bytes per source pixel
  Convert convert = Convert::copy;  // OpenCV's order is BGR(A): rgb8 and rgba8 are swapped, bgr8 and bgra8 copied
  if (encoding == "rgb8") in_pixel = 3, convert = Convert::swap_red_blue;
  else if (encoding == "bgr8") in_pixel = 3;
  else if (encoding == "rgba8") in_pixel = 4, convert = Convert::swap_red_blue;
  else if (encoding == "bgra8") in_pixel = 4;
  else if (encoding == "mono8" || encoding == "8UC1") in_pixel = 1;
  else if (encoding == "mono16" || encoding == "16UC1") in_pixel = 2, convert = Convert::mono16;
  else if (encoding == "32FC1") in_pixel = 4, convert = Convert::depth_float;
  else
    throw std::runtime_error("Image encoding '" + encoding +
                             "' cannot be written as PNG (supported: rgb8, bgr8, rgba8, bgra8, mono8, 8UC1, mono16, "
                             "16UC1, 32FC1)");
  if (width == 0 || height == 0 || width > 0x7fffffff || height > 0x7fffffff)
    throw std::runtime_error("Image of " + std::to_string(width) + "x" + std::to_string(height) +
                             " cannot be written as PNG");
  if (step < width * in_pixel)
    throw std::runtime_error("Image step " + std::to_string(step) + " is less than width " + std::to_string(width) +
                             " x " + std::to_string(in_pixel) + " bytes of " + encoding);
  if (data.count < step * (height - 1) + width * in_pixel)
    throw std::runtime_error("Image data holds " + std::to_string(data.count) + " bytes, less than height " +
                             std::to_string(height) + " x step " + std::to_string(step));
  // The message's bytes, not copied: OpenCV only reads them.
  const int channels = convert == Convert::mono16 || convert == Convert::depth_float ? 1 : static_cast<int>(in_pixel);
  const cv::Mat in(static_cast<int>(height), static_cast<int>(width * in_pixel / channels), CV_8UC(channels),
                   const_cast<std::uint8_t*>(data.data), static_cast<std::size_t>(step));
  gpipm::viz::write_png(picture_of(in, convert, big_endian), path);
}

}  // namespace gpipm::bag::detail
