#include "gpipm_perception/cloud_io.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace gpipm::perception {

namespace {

[[noreturn]] void bad_pcd(const std::string& path, const std::string& why) {
  throw CloudError("PCD file '" + path + "': " + why);
}

bool is_number(const std::string& token) {
  if (token == "nan" || token == "NaN" || token == "-nan" || token == "inf" || token == "-inf") return true;
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return !token.empty() && end == token.c_str() + token.size();
}

// The header lines of a PCD file, read up to its DATA line; `in` is left at the first byte of the data.
struct PcdHeader {
  std::map<std::string, std::vector<std::string>> lines;
  std::string data;  // the DATA line's format
};

PcdHeader read_pcd_header(const std::string& path, std::istream& in) {
  static const std::set<std::string> keys = {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT",
                                             "VIEWPOINT", "POINTS", "DATA"};
  PcdHeader header;
  std::string line;
  int line_number = 0;
  while (header.data.empty() && std::getline(in, line)) {
    ++line_number;
    if (line.size() > 4096 || line.find('\0') != std::string::npos)
      bad_pcd(path, "line " + std::to_string(line_number) + " is not a PCD header line (binary or overlong)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    std::vector<std::string> values;
    while (words >> word) values.push_back(word);
    if (!keys.count(key))
      bad_pcd(path, "line " + std::to_string(line_number) + " starts with '" + key.substr(0, 40) +
                        "', not a PCD header keyword (is this a PCD file?)");
    if (key == "DATA") header.data = values.empty() ? std::string("?") : values[0];
    header.lines[key] = std::move(values);
  }
  if (header.data.empty()) bad_pcd(path, "the header has no DATA line");
  if (header.data != "ascii" && header.data != "binary" && header.data != "binary_compressed")
    bad_pcd(path, "DATA is '" + header.data + "'; expected ascii, binary or binary_compressed");
  for (const char* key : {"FIELDS", "SIZE", "TYPE", "WIDTH"})
    if (!header.lines.count(key) || header.lines[key].empty())
      bad_pcd(path, std::string("the header has no ") + key + " line");
  return header;
}

// What the header's sizes add up to.
struct PcdLayout {
  uint64_t point_bytes = 0, values_per_point = 0, points = 0;
};

uint64_t whole_number(const std::string& path, const std::string& key, const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 12)
    bad_pcd(path, key + " is '" + text + "', not a whole number of sensible size");
  return std::stoull(text);
}

PcdLayout pcd_layout(const std::string& path, std::map<std::string, std::vector<std::string>>& header) {
  const auto first = [&](const char* key) -> const std::string* {
    return header.count(key) && !header[key].empty() ? &header[key][0] : nullptr;
  };
  const size_t fields = header["FIELDS"].size();
  if (header["SIZE"].size() != fields || header["TYPE"].size() != fields ||
      (header.count("COUNT") && header["COUNT"].size() != fields))
    bad_pcd(path, "FIELDS names " + std::to_string(fields) + " fields but SIZE, TYPE or COUNT give another number");
  PcdLayout layout;
  for (size_t f = 0; f < fields; ++f) {
    const uint64_t size = whole_number(path, "SIZE", header["SIZE"][f]);
    const uint64_t count = header.count("COUNT") ? whole_number(path, "COUNT", header["COUNT"][f]) : 1;
    if (size != 1 && size != 2 && size != 4 && size != 8)
      bad_pcd(path, "field size " + std::to_string(size) + " is not 1, 2, 4 or 8");
    layout.point_bytes += size * count;
    layout.values_per_point += count;
  }
  const uint64_t width = whole_number(path, "WIDTH", header["WIDTH"][0]);
  const uint64_t height = first("HEIGHT") ? whole_number(path, "HEIGHT", *first("HEIGHT")) : 1;
  layout.points = first("POINTS") ? whole_number(path, "POINTS", *first("POINTS")) : width * height;
  if (layout.points != width * height)
    bad_pcd(path, "POINTS " + std::to_string(layout.points) + " is not WIDTH x HEIGHT = " +
                      std::to_string(width * height));
  return layout;
}

void check_compressed_data(const std::string& path, std::istream& in, uint64_t remaining, const PcdLayout& layout) {
  const uint64_t bytes = layout.points * layout.point_bytes;
  uint32_t sizes[2] = {0, 0};
  if (remaining < 8 || !in.read(reinterpret_cast<char*>(sizes), 8)) bad_pcd(path, "compressed data ends before its sizes");
  if (sizes[0] > remaining - 8)
    bad_pcd(path, "compressed data claims " + std::to_string(sizes[0]) + " bytes, the file has " +
                      std::to_string(remaining - 8));
  if (sizes[1] != bytes)
    bad_pcd(path, "compressed data unpacks to " + std::to_string(sizes[1]) + " bytes, but " +
                      std::to_string(layout.points) + " points of " + std::to_string(layout.point_bytes) +
                      " bytes are " + std::to_string(bytes));
}

// Only numbers, as many per line as the fields, and as many lines as the points.
void check_ascii_data(const std::string& path, std::istream& in, uint64_t remaining, const PcdLayout& layout) {
  // Each point is a line of at least two bytes (a digit and a newline): a count beyond that is not in the file.
  if (layout.points * 2 > remaining + 1)
    bad_pcd(path, std::to_string(layout.points) + " points cannot fit in the " + std::to_string(remaining) +
                      " bytes of data");
  std::string line;
  uint64_t rows = 0;
  while (rows < layout.points && std::getline(in, line)) {
    std::istringstream words(line);
    std::string word;
    uint64_t n = 0;
    while (words >> word) {
      if (!is_number(word))
        bad_pcd(path, "data line " + std::to_string(rows + 1) + " has '" + word.substr(0, 40) + "', not a number");
      ++n;
    }
    if (n == 0) continue;
    if (n != layout.values_per_point)
      bad_pcd(path, "data line " + std::to_string(rows + 1) + " has " + std::to_string(n) +
                        " values, the fields need " + std::to_string(layout.values_per_point));
    ++rows;
  }
  if (rows < layout.points)
    bad_pcd(path, "the header promises " + std::to_string(layout.points) + " points, the data has " +
                      std::to_string(rows));
}

uint64_t pcd_file_size(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) bad_pcd(path, "is a directory, not a file");
  if (!std::filesystem::exists(path, ec)) throw CloudError("PCD file '" + path + "' does not exist");
  const auto file_size = std::filesystem::file_size(path, ec);
  if (ec) bad_pcd(path, "cannot read its size (" + ec.message() + ")");
  if (file_size == 0) bad_pcd(path, "is empty");
  return file_size;
}

}  // namespace

// What PCL's reader trusts without checking (it crashes on some files and reads others as points), checked first:
// a header with every line the data needs, sizes that agree with each other and with the file's length, and for
// ASCII data only numbers, as many per line as the fields.
void check_pcd_file(const std::string& path) {
  const uint64_t file_size = pcd_file_size(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) bad_pcd(path, "cannot be opened");
  PcdHeader header = read_pcd_header(path, in);
  const PcdLayout layout = pcd_layout(path, header.lines);
  const uint64_t data_start = static_cast<uint64_t>(in.tellg());
  const uint64_t remaining = file_size - std::min<uint64_t>(file_size, data_start);
  if (header.data == "binary" && layout.points * layout.point_bytes > remaining)
    bad_pcd(path, std::to_string(layout.points) + " points of " + std::to_string(layout.point_bytes) +
                      " bytes need " + std::to_string(layout.points * layout.point_bytes) +
                      " bytes of data, the file has " + std::to_string(remaining));
  if (header.data == "binary_compressed") check_compressed_data(path, in, remaining, layout);
  if (header.data == "ascii") check_ascii_data(path, in, remaining, layout);
}

sensor_msgs::msg::PointCloud2 load_pcd(const std::string& path) {
  check_pcd_file(path);
  pcl::PCLPointCloud2 pc;
  pcl::PCDReader reader;
  // PCL prints its own diagnostics to stderr; the return code is what we act on.
  if (reader.read(path, pc) < 0) throw CloudError("cannot read PCD file '" + path + "' (malformed header or data)");
  sensor_msgs::msg::PointCloud2 m;
  m.header.frame_id = pc.header.frame_id;
  m.height = pc.height;
  m.width = pc.width;
  for (const auto& f : pc.fields) {
    sensor_msgs::msg::PointField mf;
    mf.name = f.name;
    mf.offset = f.offset;
    mf.datatype = f.datatype;
    mf.count = f.count;
    m.fields.push_back(std::move(mf));
  }
  m.is_bigendian = pc.is_bigendian != 0;
  m.point_step = pc.point_step;
  m.row_step = pc.row_step;
  m.data = std::move(pc.data);
  m.is_dense = pc.is_dense != 0;
  validate_cloud(m, "PCD file '" + path + "'");
  return m;
}

namespace {
uint32_t field_size(uint8_t datatype) {
  switch (datatype) {
    case sensor_msgs::msg::PointField::INT8: case sensor_msgs::msg::PointField::UINT8: return 1;
    case sensor_msgs::msg::PointField::INT16: case sensor_msgs::msg::PointField::UINT16: return 2;
    case sensor_msgs::msg::PointField::INT32: case sensor_msgs::msg::PointField::UINT32: case sensor_msgs::msg::PointField::FLOAT32: return 4;
    case sensor_msgs::msg::PointField::FLOAT64: return 8;
    default: return 0;
  }
}
}  // namespace

void validate_cloud(const sensor_msgs::msg::PointCloud2& c, const std::string& what) {
  for (const auto& f : c.fields) {
    const uint32_t size = field_size(f.datatype);
    if (size == 0)
      throw CloudError(what + ": field '" + f.name + "' has unknown datatype " + std::to_string(f.datatype));
    if (static_cast<uint64_t>(f.offset) + static_cast<uint64_t>(size) * std::max<uint32_t>(f.count, 1) > c.point_step)
      throw CloudError(what + ": field '" + f.name + "' ends past point_step " + std::to_string(c.point_step));
  }
  const uint64_t points = static_cast<uint64_t>(c.width) * c.height;
  if (points > 0 && c.row_step < static_cast<uint64_t>(c.width) * c.point_step)
    throw CloudError(what + ": row_step " + std::to_string(c.row_step) + " is smaller than width " +
                     std::to_string(c.width) + " x point_step " + std::to_string(c.point_step));
  const uint64_t expected = static_cast<uint64_t>(c.row_step) * c.height;
  if (c.data.size() != expected)
    throw CloudError(what + ": data has " + std::to_string(c.data.size()) + " bytes, but height " +
                     std::to_string(c.height) + " x row_step " + std::to_string(c.row_step) + " = " +
                     std::to_string(expected));
}

size_t count_finite_points(const sensor_msgs::msg::PointCloud2& c) {
  int ox = -1, oy = -1, oz = -1;
  for (const auto& f : c.fields) {
    if (f.datatype != sensor_msgs::msg::PointField::FLOAT32) continue;
    if (f.name == "x") ox = static_cast<int>(f.offset);
    if (f.name == "y") oy = static_cast<int>(f.offset);
    if (f.name == "z") oz = static_cast<int>(f.offset);
  }
  if (ox < 0 || oy < 0 || oz < 0) return 0;
  size_t n = 0;
  for (uint32_t r = 0; r < c.height; ++r) {
    const uint8_t* row = c.data.data() + static_cast<size_t>(r) * c.row_step;
    for (uint32_t i = 0; i < c.width; ++i) {
      const uint8_t* p = row + static_cast<size_t>(i) * c.point_step;
      float x, y, z;
      std::memcpy(&x, p + ox, 4);
      std::memcpy(&y, p + oy, 4);
      std::memcpy(&z, p + oz, 4);
      n += std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
    }
  }
  return n;
}

void set_xyz_color_layout(sensor_msgs::msg::PointCloud2& cloud, const char* color_name, uint8_t color_datatype) {
  cloud.fields.clear();
  const char* names[] = {"x", "y", "z", color_name};
  for (uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::msg::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = i < 3 ? sensor_msgs::msg::PointField::FLOAT32 : color_datatype;
    f.count = 1;
    cloud.fields.push_back(std::move(f));
  }
  cloud.point_step = 16;
}

}  // namespace gpipm::perception
