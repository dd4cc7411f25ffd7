#include "gpipm_sim/world_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gpipm_sim/mesh_io.hpp"
#include "gpipm_sim/stable_poses.hpp"

namespace gpipm::sim {

namespace {

class Reader {
 public:
  Reader(std::string source, std::string base_directory)
      : source_(std::move(source)), base_directory_(std::move(base_directory)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    std::ostringstream s;
    s << source_;
    if (node.IsDefined() && node.Mark().line >= 0) s << ':' << node.Mark().line + 1;
    s << ": " << what;
    throw WorldError(s.str());
  }

  double number(const YAML::Node& node, const std::string& key) const {
    try {
      const double v = node.as<double>();
      if (!std::isfinite(v)) fail(node, key + " is not finite");
      return v;
    } catch (const YAML::Exception&) {
      fail(node, key + ": expected a number, got '" + (node.IsScalar() ? node.Scalar() : std::string("a non-scalar")) + "'");
    }
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key + ": expected a string");
    return node.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key, std::size_t min_n, std::size_t max_n) const {
    if (!node.IsSequence() || node.size() < min_n || node.size() > max_n) {
      std::ostringstream s;
      s << key << ": expected a list of " << min_n;
      if (max_n != min_n) s << " to " << max_n;
      s << " numbers";
      fail(node, s.str());
    }
    std::vector<double> out;
    for (const auto& item : node) out.push_back(number(item, key));
    return out;
  }

  Rgb8 colour(const YAML::Node& node, const std::string& key) const {
    const auto c = numbers(node, key, 3, 3);
    for (double v : c) {
      if (v < 0 || v > 255 || v != std::floor(v)) fail(node, key + ": colour components are integers 0..255");
    }
    return {static_cast<uint8_t>(c[0]), static_cast<uint8_t>(c[1]), static_cast<uint8_t>(c[2])};
  }

  void only_keys(const YAML::Node& node, const std::vector<std::string>& allowed, const std::string& what) const {
    if (!node.IsMap()) fail(node, what + ": expected a mapping");
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += " " + a;
        fail(kv.first, what + ": unknown key '" + key + "' (known:" + list + ")");
      }
    }
  }

  WorldObject object(const YAML::Node& node, const Table& table) const {
    only_keys(node, {"id", "category", "parameters", "colour", "mesh", "position", "orientation", "stable_pose", "yaw"},
              "object");
    WorldObject o;
    if (!node["id"]) fail(node, "object without 'id'");
    const double id = number(node["id"], "id");
    if (id < 1 || id != std::floor(id) || id > 1e9) fail(node["id"], "id must be an integer >= 1");
    o.id = static_cast<int>(id);
    if (!node["category"]) fail(node, "object " + std::to_string(o.id) + " without 'category'");
    o.model.category = text(node["category"], "category");
    if (!is_model_category(o.model.category)) {
      std::string known;
      for (const auto& c : model_categories()) known += " " + c;
      fail(node["category"], "unknown category '" + o.model.category + "' (known:" + known + ")");
    }
    if (node["parameters"]) {
      const YAML::Node p = node["parameters"];
      if (!p.IsMap()) fail(p, "parameters: expected a mapping");
      for (const auto& kv : p) o.model.parameters[kv.first.Scalar()] = number(kv.second, kv.first.Scalar());
    }
    o.model.colour = node["colour"] ? colour(node["colour"], "colour") : category_palette(o.model.category).front();
    if (node["mesh"]) {
      o.mesh_file = text(node["mesh"], "mesh");
      if (!base_directory_.empty() && std::filesystem::path(o.mesh_file).is_relative()) {
        o.mesh_file = (std::filesystem::path(base_directory_) / o.mesh_file).lexically_normal().string();
      }
    }
    try {
      prepare(o);
    } catch (const ModelError& e) {
      fail(node["parameters"] ? node["parameters"] : node, e.what());
    } catch (const MeshError& e) {
      fail(node["mesh"], e.what());
    } catch (const std::exception& e) {
      fail(node, std::string("object ") + std::to_string(o.id) + ": " + e.what());
    }
    if (!node["position"]) fail(node, "object " + std::to_string(o.id) + " without 'position'");
    const auto position = numbers(node["position"], "position", 2, 3);
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    if (node["orientation"]) {
      if (node["stable_pose"] || node["yaw"]) fail(node, "give either 'orientation' or 'stable_pose'/'yaw', not both");
      const auto q = numbers(node["orientation"], "orientation", 4, 4);
      Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
      if (std::abs(quaternion.norm() - 1.0) > 1e-6) fail(node["orientation"], "orientation must be a unit quaternion (w x y z)");
      rotation = quaternion.normalized().toRotationMatrix();
    } else {
      const auto poses = stable_poses(*o.mesh);
      std::size_t index = 0;
      if (node["stable_pose"]) {
        const double k = number(node["stable_pose"], "stable_pose");
        if (k < 0 || k != std::floor(k) || k >= static_cast<double>(poses.size())) {
          fail(node["stable_pose"], "stable_pose " + std::to_string(k) + " out of range: the model has " +
                                        std::to_string(poses.size()) + " stable poses");
        }
        index = static_cast<std::size_t>(k);
      }
      const double yaw = node["yaw"] ? number(node["yaw"], "yaw") * M_PI / 180.0 : 0.0;
      rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * poses.at(index).rotation;
    }
    if (position.size() == 2) {
      // Only x y: the object is put on the table, its centre of mass over (x, y).
      o.pose = resting_pose(*o.mesh, rotation, 0.0, {position[0], position[1]}, table.height);
    } else {
      o.pose.linear() = rotation;
      o.pose.translation() = Eigen::Vector3d(position[0], position[1], position[2]);
    }
    return o;
  }

 private:
  std::string source_;
  std::string base_directory_;
};

void emit_object(YAML::Emitter& out, const WorldObject& o) {
  out << YAML::BeginMap;
  out << YAML::Key << "id" << YAML::Value << o.id;
  out << YAML::Key << "category" << YAML::Value << o.model.category;
  if (o.mesh_file.empty()) {
    out << YAML::Key << "parameters" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [k, v] : o.model.parameters) out << YAML::Key << k << YAML::Value << v;
    out << YAML::EndMap;
  } else {
    out << YAML::Key << "mesh" << YAML::Value << o.mesh_file;
  }
  out << YAML::Key << "colour" << YAML::Value << YAML::Flow << YAML::BeginSeq << int(o.model.colour.r)
      << int(o.model.colour.g) << int(o.model.colour.b) << YAML::EndSeq;
  const Eigen::Vector3d t = o.pose.translation();
  out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.x() << t.y() << t.z()
      << YAML::EndSeq;
  const Eigen::Quaterniond q(o.pose.linear());
  out << YAML::Key << "orientation" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.w() << q.x() << q.y()
      << q.z() << YAML::EndSeq;
  out << YAML::EndMap;
}

}  // namespace

World parse_world(const std::string& yaml_text, const std::string& source_name, const std::string& base_directory) {
  Reader reader(source_name, base_directory);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw WorldError(source_name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax: " + e.msg);
  }
  if (!root.IsMap()) throw WorldError(source_name + ": a world file is a YAML mapping (name, table, objects)");
  reader.only_keys(root, {"name", "seed", "table", "objects", "removed"}, "world");
  World world;
  if (root["name"]) world.name = reader.text(root["name"], "name");
  if (root["seed"]) {
    try {
      world.seed = root["seed"].as<uint64_t>();
    } catch (const YAML::Exception&) {
      reader.fail(root["seed"], "seed: expected an unsigned integer");
    }
  }
  if (const YAML::Node t = root["table"]) {
    reader.only_keys(t, {"size", "height", "thickness", "colour"}, "table");
    if (t["size"]) {
      const auto s = reader.numbers(t["size"], "table size", 2, 2);
      if (s[0] <= 0 || s[1] <= 0) reader.fail(t["size"], "table size must be positive");
      world.table.size = {s[0], s[1]};
    }
    if (t["height"]) world.table.height = reader.number(t["height"], "table height");
    if (t["thickness"]) {
      world.table.thickness = reader.number(t["thickness"], "table thickness");
      if (world.table.thickness <= 0) reader.fail(t["thickness"], "table thickness must be positive");
    }
    if (t["colour"]) world.table.colour = reader.colour(t["colour"], "table colour");
  }
  std::vector<YAML::Node> object_nodes;
  if (const YAML::Node objects = root["objects"]) {
    if (!objects.IsSequence()) reader.fail(objects, "objects: expected a list");
    for (const auto& node : objects) {
      world.objects.push_back(reader.object(node, world.table));
      object_nodes.push_back(node);
    }
  }
  if (const YAML::Node removed = root["removed"]) {
    if (!removed.IsSequence()) reader.fail(removed, "removed: expected a list");
    for (const auto& node : removed) {
      reader.only_keys(node, {"bin", "object"}, "removed entry");
      if (!node["bin"] || !node["object"]) reader.fail(node, "removed entry needs 'bin' and 'object'");
      world.removed.push_back({reader.object(node["object"], world.table), reader.text(node["bin"], "bin")});
    }
  }
  // Physically impossible placements are reported at the object they concern.
  const auto problems = check_world(world);
  if (!problems.empty()) {
    for (std::size_t k = 0; k < world.objects.size(); ++k) {
      const std::string tag = "object " + std::to_string(world.objects[k].id) + " ";
      for (const auto& p : problems) {
        if (p.rfind(tag, 0) == 0) reader.fail(object_nodes[k], p);
      }
    }
    throw WorldError(source_name + ": " + problems.front());
  }
  return world;
}

World load_world(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw WorldError(path + ": cannot open the world file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_world(buffer.str(), path, std::filesystem::path(path).parent_path().string());
}

std::string world_to_yaml(const World& world) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << world.name;
  out << YAML::Key << "seed" << YAML::Value << world.seed;
  out << YAML::Key << "table" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "size" << YAML::Value << YAML::Flow << YAML::BeginSeq << world.table.size.x()
      << world.table.size.y() << YAML::EndSeq;
  out << YAML::Key << "height" << YAML::Value << world.table.height;
  out << YAML::Key << "thickness" << YAML::Value << world.table.thickness;
  out << YAML::Key << "colour" << YAML::Value << YAML::Flow << YAML::BeginSeq << int(world.table.colour.r)
      << int(world.table.colour.g) << int(world.table.colour.b) << YAML::EndSeq;
  out << YAML::EndMap;
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const auto& o : world.objects) emit_object(out, o);
  out << YAML::EndSeq;
  if (!world.removed.empty()) {
    out << YAML::Key << "removed" << YAML::Value << YAML::BeginSeq;
    for (const auto& r : world.removed) {
      out << YAML::BeginMap << YAML::Key << "bin" << YAML::Value << r.bin << YAML::Key << "object" << YAML::Value;
      emit_object(out, r.object);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void save_world(const World& world, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw WorldError(path + ": cannot open for writing");
  out << world_to_yaml(world);
  if (!out) throw WorldError(path + ": write error");
}

}  // namespace gpipm::sim
