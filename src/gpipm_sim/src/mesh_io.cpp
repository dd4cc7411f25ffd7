#include "gpipm_sim/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace gpipm::sim {

MeshError::MeshError(const std::string& file, const std::string& where, const std::string& what)
    : std::runtime_error(file + ":" + (where.empty() ? "" : where + ":") + " " + what), file_(file) {}

namespace {

std::string read_file(const std::string& path, const MeshReadOptions& options) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw MeshError(path, "", "cannot open: " + ec.message());
  if (size > options.max_file_bytes) {
    throw MeshError(path, "", "file of " + std::to_string(size) + " bytes exceeds the limit of " +
                                  std::to_string(options.max_file_bytes) + " (MeshReadOptions::max_file_bytes)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError(path, "", "cannot open for reading");
  std::string data(size, '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in.gcount()) != size) throw MeshError(path, "", "read error");
  return data;
}

std::string line_at(std::size_t line) { return std::to_string(line); }

void check_count(const std::string& path, const std::string& where, const char* what, std::size_t count,
                 std::size_t limit, const char* option) {
  if (count > limit) {
    throw MeshError(path, where, std::string(what) + " count " + std::to_string(count) + " exceeds the limit of " +
                                     std::to_string(limit) + " (MeshReadOptions::" + option + ")");
  }
}

// Face colours from vertex colours (the mean of the corners), and one mesh colour when they are all alike.
void colour_faces(TriangleMesh& mesh, const std::vector<Rgb8>& vertex_colours) {
  if (vertex_colours.empty()) return;
  mesh.face_colours.resize(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    int r = 0, g = 0, b = 0;
    for (uint32_t v : mesh.faces[f]) {
      r += vertex_colours[v].r;
      g += vertex_colours[v].g;
      b += vertex_colours[v].b;
    }
    mesh.face_colours[f] = {static_cast<uint8_t>(r / 3), static_cast<uint8_t>(g / 3), static_cast<uint8_t>(b / 3)};
  }
  if (!mesh.face_colours.empty() &&
      std::all_of(mesh.face_colours.begin(), mesh.face_colours.end(),
                  [&](const Rgb8& c) { return c == mesh.face_colours.front(); })) {
    mesh.colour = mesh.face_colours.front();
    mesh.face_colours.clear();
  }
}

void validate(TriangleMesh& mesh, const std::string& path, const MeshReadOptions& options) {
  if (mesh.vertices.empty()) throw MeshError(path, "", "empty mesh: no vertices");
  if (mesh.faces.empty()) throw MeshError(path, "", "empty mesh: no faces");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) throw MeshError(path, "", "vertex " + std::to_string(i) + " is not finite");
  }
  const ManifoldReport report = check_manifold(mesh);
  if (report.non_manifold_edges > 0 && !options.allow_non_manifold) {
    throw MeshError(path, "", "non-manifold: " + std::to_string(report.non_manifold_edges) +
                                  " edges are shared by more than two faces (first: vertices " +
                                  std::to_string(report.first_non_manifold_edge[0]) + "-" +
                                  std::to_string(report.first_non_manifold_edge[1]) + ")");
  }
  if (report.boundary_edges > 0 && options.require_closed) {
    throw MeshError(path, "", "open surface: " + std::to_string(report.boundary_edges) + " boundary edges");
  }
}

// ---- PLY ----

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

bool ply_type(const std::string& name, PlyType& type) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::int8},     {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},   {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16}, {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},   {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32}, {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const auto& [n, t] : names) {
    if (name == n) {
      type = t;
      return true;
    }
  }
  return false;
}

std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::int8:
    case PlyType::uint8: return 1;
    case PlyType::int16:
    case PlyType::uint16: return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32: return 4;
    case PlyType::float64: return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;
  bool is_list = false;
  PlyType count_type = PlyType::uint8;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::size_t header_line = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { ascii, binary_le, binary_be };

// Reads values one by one from the body, binary or ASCII, and knows where it is for error messages.
class PlyBody {
 public:
  PlyBody(const std::string& path, const std::string& data, std::size_t offset, std::size_t line, PlyFormat format)
      : path_(path), data_(data), pos_(offset), line_(line), format_(format) {}

  double read(PlyType type, const std::string& what) {
    if (format_ == PlyFormat::ascii) return read_ascii(what);
    const std::size_t n = ply_size(type);
    if (pos_ + n > data_.size()) {
      throw MeshError(path_, "byte " + std::to_string(pos_), "file ends while reading " + what);
    }
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + pos_, n);
    pos_ += n;
    if (format_ == PlyFormat::binary_be) std::reverse(bytes, bytes + n);
    switch (type) {
      case PlyType::int8: return static_cast<int8_t>(bytes[0]);
      case PlyType::uint8: return bytes[0];
      case PlyType::int16: { int16_t v; std::memcpy(&v, bytes, 2); return v; }
      case PlyType::uint16: { uint16_t v; std::memcpy(&v, bytes, 2); return v; }
      case PlyType::int32: { int32_t v; std::memcpy(&v, bytes, 4); return v; }
      case PlyType::uint32: { uint32_t v; std::memcpy(&v, bytes, 4); return v; }
      case PlyType::float32: { float v; std::memcpy(&v, bytes, 4); return v; }
      case PlyType::float64: { double v; std::memcpy(&v, bytes, 8); return v; }
    }
    return 0;
  }

  // ASCII: every element instance is one line.
  void end_of_record(const std::string& what) {
    if (format_ != PlyFormat::ascii) return;
    while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\r')) ++pos_;
    if (pos_ < data_.size() && data_[pos_] != '\n') {
      throw MeshError(path_, line_at(line_), "extra values at the end of " + what);
    }
    if (pos_ < data_.size()) ++pos_;
    ++line_;
  }

  std::string where() const {
    return format_ == PlyFormat::ascii ? line_at(line_) : "byte " + std::to_string(pos_);
  }
  std::size_t remaining() const { return data_.size() - pos_; }

 private:
  double read_ascii(const std::string& what) {
    while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\r')) ++pos_;
    if (pos_ >= data_.size() || data_[pos_] == '\n') {
      throw MeshError(path_, line_at(line_), pos_ >= data_.size() ? "file ends while reading " + what
                                                                  : "line ends while reading " + what);
    }
    const char* start = data_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    if (end == start || (*end != ' ' && *end != '\t' && *end != '\n' && *end != '\r' && *end != '\0')) {
      std::size_t n = 0;
      while (start[n] && !std::isspace(static_cast<unsigned char>(start[n])) && n < 20) ++n;
      throw MeshError(path_, line_at(line_), "'" + std::string(start, n) + "' is not a number (" + what + ")");
    }
    pos_ += static_cast<std::size_t>(end - start);
    return v;
  }

  const std::string& path_;
  const std::string& data_;
  std::size_t pos_;
  std::size_t line_;
  PlyFormat format_;
};

// The header's elements, up to "end_header"; `body_offset` and `lines` (read so far) say where the data starts.
struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0, lines = 0;
};

PlyElement ply_element(const std::string& path, std::size_t line, std::istringstream& words, const std::string& text,
                       const MeshReadOptions& options) {
  PlyElement e;
  long long count = -1;
  words >> e.name >> count;
  if (e.name.empty() || count < 0) throw MeshError(path, line_at(line), "malformed element line '" + text + "'");
  e.count = static_cast<std::size_t>(count);
  e.header_line = line;
  if (e.name == "vertex") check_count(path, line_at(line), "vertex", e.count, options.max_vertices, "max_vertices");
  if (e.name == "face") check_count(path, line_at(line), "face", e.count, options.max_faces, "max_faces");
  return e;
}

PlyProperty ply_property(const std::string& path, std::size_t line, std::istringstream& words,
                         const std::string& text) {
  PlyProperty p;
  std::string type;
  words >> type;
  if (type == "list") {
    std::string count_type, item_type;
    words >> count_type >> item_type >> p.name;
    p.is_list = true;
    if (!ply_type(count_type, p.count_type) || !ply_type(item_type, p.type)) {
      throw MeshError(path, line_at(line), "unknown type in '" + text + "'");
    }
  } else {
    words >> p.name;
    if (!ply_type(type, p.type)) throw MeshError(path, line_at(line), "unknown property type '" + type + "'");
  }
  if (p.name.empty()) throw MeshError(path, line_at(line), "property without a name");
  return p;
}

PlyFormat ply_format(const std::string& path, std::size_t line, std::istringstream& words) {
  std::string f;
  words >> f;
  if (f == "ascii") return PlyFormat::ascii;
  if (f == "binary_little_endian") return PlyFormat::binary_le;
  if (f == "binary_big_endian") return PlyFormat::binary_be;
  throw MeshError(path, line_at(line), "unknown format '" + f + "'");
}

// Header: text lines up to "end_header".
PlyHeader read_ply_header(const std::string& path, const std::string& data, const MeshReadOptions& options) {
  PlyHeader header;
  std::size_t& pos = header.body_offset;
  std::size_t& line = header.lines;
  bool have_format = false, have_end = false;
  while (pos < data.size() && !have_end) {
    const std::size_t eol = data.find('\n', pos);
    std::string text = data.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
    pos = eol == std::string::npos ? data.size() : eol + 1;
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream words(text);
    std::string keyword;
    words >> keyword;
    if (line == 1) {
      if (keyword != "ply") throw MeshError(path, line_at(line), "not a PLY file (first line is not 'ply')");
    } else if (keyword == "format") {
      header.format = ply_format(path, line, words);
      have_format = true;
    } else if (keyword == "element") {
      header.elements.push_back(ply_element(path, line, words, text, options));
    } else if (keyword == "property") {
      if (header.elements.empty()) throw MeshError(path, line_at(line), "property before any element");
      header.elements.back().properties.push_back(ply_property(path, line, words, text));
    } else if (keyword == "end_header") {
      have_end = true;
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      throw MeshError(path, line_at(line), "unknown header keyword '" + keyword + "'");
    }
  }
  if (!have_end) throw MeshError(path, line_at(line), "header has no 'end_header' (truncated or not a PLY file)");
  if (!have_format) throw MeshError(path, "2", "header has no 'format' line");
  return header;
}

// Binary data smaller than the declared counts need is refused before allocating for them.
void check_binary_size(const std::string& path, const PlyElement& e, const PlyBody& body) {
  std::size_t min_size = 0;
  for (const auto& p : e.properties) min_size += p.is_list ? ply_size(p.count_type) : ply_size(p.type);
  if (min_size > 0 && e.count > body.remaining() / min_size) {
    throw MeshError(path, body.where(), "element '" + e.name + "' declares " + std::to_string(e.count) +
                                            " items (header line " + std::to_string(e.header_line) + ") but only " +
                                            std::to_string(body.remaining()) + " bytes remain: truncated file");
  }
}

// Which properties of an element are the coordinates, the colour and the face's vertex list (-1: none).
struct PlyColumns {
  int x = -1, y = -1, z = -1, red = -1, green = -1, blue = -1, list = -1;
};

PlyColumns ply_columns(const PlyElement& e) {
  PlyColumns c;
  for (std::size_t k = 0; k < e.properties.size(); ++k) {
    const std::string& n = e.properties[k].name;
    if (n == "x") c.x = int(k);
    else if (n == "y") c.y = int(k);
    else if (n == "z") c.z = int(k);
    else if (n == "red" || n == "diffuse_red") c.red = int(k);
    else if (n == "green" || n == "diffuse_green") c.green = int(k);
    else if (n == "blue" || n == "diffuse_blue") c.blue = int(k);
    else if (e.properties[k].is_list && (n == "vertex_indices" || n == "vertex_index")) c.list = int(k);
  }
  return c;
}

// The body of a PLY file element by element into a mesh: vertices (with their colours) and faces (fanned into
// triangles), each checked against what came before.
class PlyMeshReader {
 public:
  PlyMeshReader(const std::string& path, PlyBody& body, const MeshReadOptions& options)
      : path_(path), body_(body), options_(options) {}
  void read(const PlyElement& e, bool binary);
  TriangleMesh finish();

 private:
  void read_list(const PlyProperty& p, const std::string& what, bool polygon_list);
  void add_polygon(const std::string& what);
  void add_vertex(const PlyElement& e, const PlyColumns& c);

  const std::string& path_;
  PlyBody& body_;
  const MeshReadOptions& options_;
  TriangleMesh mesh_;
  std::vector<Rgb8> vertex_colours_;
  std::vector<double> values_;
  std::vector<uint32_t> polygon_;
};

void PlyMeshReader::read(const PlyElement& e, bool binary) {
  const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
  if (binary) check_binary_size(path_, e, body_);
  const PlyColumns c = ply_columns(e);
  if (is_vertex) {
    if (c.x < 0 || c.y < 0 || c.z < 0) {
      throw MeshError(path_, line_at(e.header_line), "element 'vertex' lacks an x, y or z property");
    }
    mesh_.vertices.reserve(e.count);
  }
  if (is_face && c.list < 0) throw MeshError(path_, line_at(e.header_line), "element 'face' has no 'vertex_indices' list");
  values_.assign(e.properties.size(), 0.0);
  for (std::size_t item = 0; item < e.count; ++item) {
    const std::string what = e.name + " " + std::to_string(item);
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      if (!p.is_list) {
        values_[k] = body_.read(p.type, what + " property '" + p.name + "'");
        continue;
      }
      const bool polygon_list = static_cast<int>(k) == c.list && is_face;
      read_list(p, what, polygon_list);
      if (polygon_list) add_polygon(what);
    }
    body_.end_of_record(what);
    if (is_vertex) add_vertex(e, c);
  }
}

// A list property; the indices of a face's vertex list are checked and kept in polygon_.
void PlyMeshReader::read_list(const PlyProperty& p, const std::string& what, bool polygon_list) {
  const double n = body_.read(p.count_type, what + " list length");
  if (!(n >= 0) || n > 1e6 || n != std::floor(n)) {
    throw MeshError(path_, body_.where(), "bad list length " + std::to_string(n) + " in " + what);
  }
  polygon_.clear();
  for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j) {
    const double idx = body_.read(p.type, what + " index " + std::to_string(j));
    if (!polygon_list) continue;
    if (!(idx >= 0) || idx >= static_cast<double>(mesh_.vertices.size()) || idx != std::floor(idx)) {
      throw MeshError(path_, body_.where(), what + " refers to vertex " + std::to_string(idx) + " but there are " +
                                                std::to_string(mesh_.vertices.size()) + " vertices");
    }
    polygon_.push_back(static_cast<uint32_t>(idx));
  }
}

void PlyMeshReader::add_polygon(const std::string& what) {
  if (polygon_.size() < 3) throw MeshError(path_, body_.where(), what + " has fewer than 3 vertices");
  for (std::size_t j = 1; j + 1 < polygon_.size(); ++j) mesh_.faces.push_back({polygon_[0], polygon_[j], polygon_[j + 1]});
  check_count(path_, body_.where(), "face (after triangulation)", mesh_.faces.size(), options_.max_faces, "max_faces");
}

void PlyMeshReader::add_vertex(const PlyElement& e, const PlyColumns& c) {
  mesh_.vertices.emplace_back(static_cast<float>(values_[c.x]), static_cast<float>(values_[c.y]),
                              static_cast<float>(values_[c.z]));
  if (c.red < 0 || c.green < 0 || c.blue < 0) return;
  // Integer colours are 0..255; float colours 0..1.
  const bool unit = e.properties[c.red].type == PlyType::float32 || e.properties[c.red].type == PlyType::float64;
  auto u = [unit](double v) { return static_cast<uint8_t>(std::clamp(unit ? v * 255.0 : v, 0.0, 255.0)); };
  vertex_colours_.push_back({u(values_[c.red]), u(values_[c.green]), u(values_[c.blue])});
}

TriangleMesh PlyMeshReader::finish() {
  colour_faces(mesh_, vertex_colours_);
  return std::move(mesh_);
}

}  // namespace

TriangleMesh read_ply(const std::string& path, const MeshReadOptions& options) {
  const std::string data = read_file(path, options);
  if (data.empty()) throw MeshError(path, "", "empty file");
  const PlyHeader header = read_ply_header(path, data, options);
  PlyBody body(path, data, header.body_offset, header.lines + 1, header.format);
  PlyMeshReader reader(path, body, options);
  for (const PlyElement& e : header.elements) reader.read(e, header.format != PlyFormat::ascii);
  TriangleMesh mesh = reader.finish();
  validate(mesh, path, options);
  return mesh;
}

TriangleMesh read_obj(const std::string& path, const MeshReadOptions& options) {
  const std::string data = read_file(path, options);
  if (data.empty()) throw MeshError(path, "", "empty file");
  TriangleMesh mesh;
  std::vector<Rgb8> vertex_colours;
  bool any_colour = false;
  std::istringstream in(data);
  std::string text;
  std::size_t line = 0;
  std::vector<uint32_t> polygon;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream words(text);
    std::string keyword;
    words >> keyword;
    if (keyword == "v") {
      double v[6];
      int n = 0;
      std::string word;
      while (words >> word) {
        char* end = nullptr;
        const double value = std::strtod(word.c_str(), &end);
        if (*end != '\0' || end == word.c_str()) {
          throw MeshError(path, line_at(line), "'" + word + "' is not a number in a vertex line");
        }
        if (n < 6) v[n] = value;
        ++n;
      }
      if (n != 3 && n != 4 && n != 6 && n != 7) {
        throw MeshError(path, line_at(line), "vertex line has " + std::to_string(n) + " numbers (expected 3, 4 or 6)");
      }
      mesh.vertices.emplace_back(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
      check_count(path, line_at(line), "vertex", mesh.vertices.size(), options.max_vertices, "max_vertices");
      Rgb8 c;
      if (n >= 6) {
        auto u = [](double x) { return static_cast<uint8_t>(std::clamp(x <= 1.0 ? x * 255.0 : x, 0.0, 255.0)); };
        c = {u(v[3]), u(v[4]), u(v[5])};
        any_colour = true;
      }
      vertex_colours.push_back(c);
    } else if (keyword == "f") {
      polygon.clear();
      std::string word;
      while (words >> word) {
        // "i", "i/t", "i//n", "i/t/n": the vertex index is before the first slash; negative counts from the end.
        const std::string head = word.substr(0, word.find('/'));
        char* end = nullptr;
        const long long idx = std::strtoll(head.c_str(), &end, 10);
        if (head.empty() || *end != '\0') {
          throw MeshError(path, line_at(line), "'" + word + "' is not a vertex reference");
        }
        const long long count = static_cast<long long>(mesh.vertices.size());
        const long long resolved = idx > 0 ? idx - 1 : count + idx;
        if (idx == 0 || resolved < 0 || resolved >= count) {
          throw MeshError(path, line_at(line), "face refers to vertex " + std::to_string(idx) + " but " +
                                                   std::to_string(count) + " vertices are defined so far");
        }
        polygon.push_back(static_cast<uint32_t>(resolved));
      }
      if (polygon.size() < 3) throw MeshError(path, line_at(line), "face has fewer than 3 vertices");
      for (std::size_t j = 1; j + 1 < polygon.size(); ++j) mesh.faces.push_back({polygon[0], polygon[j], polygon[j + 1]});
      check_count(path, line_at(line), "face", mesh.faces.size(), options.max_faces, "max_faces");
    }
    // vt, vn, g, o, s, usemtl, mtllib and comments carry nothing the simulator uses.
  }
  if (any_colour) colour_faces(mesh, vertex_colours);
  validate(mesh, path, options);
  return mesh;
}

TriangleMesh read_mesh(const std::string& path, const MeshReadOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".ply") return read_ply(path, options);
  if (ext == ".obj") return read_obj(path, options);
  throw MeshError(path, "", "unknown mesh format '" + ext + "' (expected .ply or .obj)");
}

namespace {

std::vector<Rgb8> vertex_colours_of(const TriangleMesh& mesh) {
  std::vector<Rgb8> colours(mesh.vertices.size(), mesh.colour);
  if (!mesh.face_colours.empty()) {
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      for (uint32_t v : mesh.faces[f]) colours[v] = mesh.face_colours[f];
    }
  }
  return colours;
}

}  // namespace

void write_ply(const TriangleMesh& mesh, const std::string& path, bool binary) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw MeshError(path, "", "cannot open for writing");
  const std::vector<Rgb8> colours = vertex_colours_of(mesh);
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment gpipm_sim\n"
      << "element vertex " << mesh.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "element face " << mesh.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    if (binary) {
      out.write(reinterpret_cast<const char*>(v.data()), 12);
      out.write(reinterpret_cast<const char*>(&colours[i]), 3);
    } else {
      out.precision(9);
      out << v.x() << ' ' << v.y() << ' ' << v.z() << ' ' << int(colours[i].r) << ' ' << int(colours[i].g) << ' '
          << int(colours[i].b) << '\n';
    }
  }
  for (const Face& f : mesh.faces) {
    if (binary) {
      const uint8_t n = 3;
      out.write(reinterpret_cast<const char*>(&n), 1);
      for (uint32_t i : f) {
        const int32_t v = static_cast<int32_t>(i);
        out.write(reinterpret_cast<const char*>(&v), 4);
      }
    } else {
      out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    }
  }
  if (!out) throw MeshError(path, "", "write error");
}

void write_obj(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw MeshError(path, "", "cannot open for writing");
  out.precision(9);
  out << "# gpipm_sim\n";
  for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const Face& f : mesh.faces) out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
  if (!out) throw MeshError(path, "", "write error");
}

}  // namespace gpipm::sim
