#include "label_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace gpipm::perception::dataset {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& where, const YAML::Node& node, const std::string& what) {
  const auto mark = node.Mark();
  throw std::runtime_error(where + (mark.line >= 0 ? " (line " + std::to_string(mark.line + 1) + ")" : "") + ": " +
                           what);
}

std::string label_of(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar()) fail(where, node, "a category must be a word");
  const std::string label = node.as<std::string>();
  if (const std::string problem = label_problem(label); !problem.empty()) fail(where, node, problem);
  return label;
}

std::size_t number_of(const YAML::Node& node, const std::string& where) {
  const std::string text = node.IsScalar() ? node.as<std::string>() : "";
  if (text.empty() || text.size() > 9 || !std::all_of(text.begin(), text.end(), ::isdigit) || std::stoul(text) == 0)
    fail(where, node, "an object number must be a whole number from 1 (as gpipm segment prints), got '" + text + "'");
  return std::stoul(text);
}

void read_objects(const YAML::Node& node, const std::string& where, CaptureLabels& out) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      if (!node[i].IsNull() && node[i].as<std::string>() != "")
        out.by_number[i + 1] = label_of(node[i], where + " objects[" + std::to_string(i) + "]");
  } else if (node.IsMap()) {
    for (const auto& kv : node) out.by_number[number_of(kv.first, where + " objects")] =
        label_of(kv.second, where + " objects." + kv.first.as<std::string>());
  } else {
    fail(where + " objects", node, "expected {NUMBER: CATEGORY, ...} or a list of categories");
  }
}

void read_positions(const YAML::Node& node, const std::string& where, CaptureLabels& out) {
  if (!node.IsSequence()) fail(where + " positions", node, "expected a list of {at: [x, y, z], label: CATEGORY}");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string at = where + " positions[" + std::to_string(i) + "]";
    const YAML::Node& p = node[i];
    if (!p.IsMap() || !p["at"] || !p["label"] || p.size() != 2) fail(at, p, "expected {at: [x, y, z], label: CATEGORY}");
    if (!p["at"].IsSequence() || p["at"].size() != 3) fail(at + " at", p["at"], "expected [x, y, z] in metres");
    PlacedLabel placed;
    try {
      for (int k = 0; k < 3; ++k) placed.at[k] = p["at"][k].as<float>();
    } catch (const YAML::Exception&) {
      fail(at + " at", p["at"], "expected three numbers (metres)");
    }
    placed.label = label_of(p["label"], at + " label");
    out.by_position.push_back(placed);
  }
}

CaptureLabels read_entry(const YAML::Node& node, const std::string& where) {
  CaptureLabels out;
  out.where = where;
  if (node.IsScalar()) {
    out.whole = label_of(node, where);
    return out;
  }
  if (!node.IsMap()) fail(where, node, "expected a category, or a map with objects, positions, radius, label");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key == "objects") read_objects(kv.second, where, out);
    else if (key == "positions") read_positions(kv.second, where, out);
    else if (key == "label") out.whole = label_of(kv.second, where + " label");
    else if (key == "radius") {
      try {
        out.radius = kv.second.as<double>();
      } catch (const YAML::Exception&) {
        out.radius = -1;
      }
      if (!(out.radius > 0)) fail(where + " radius", kv.second, "expected a distance in metres > 0");
    } else {
      fail(where + " " + key, kv.first, "unknown field (expected objects, positions, radius or label)");
    }
  }
  return out;
}

// An input as given, its file name or stem, or STEM_K of a recording.
bool names_an_input(const std::string& key, const std::vector<std::string>& inputs) {
  for (const auto& input : inputs) {
    const fs::path p(input);
    if (key == input || key == p.filename().string() || key == p.stem().string()) return true;
    const std::string stem = p.stem().string() + "_";
    if (key.rfind(stem, 0) == 0 && key.size() > stem.size() &&
        std::all_of(key.begin() + static_cast<long>(stem.size()), key.end(), ::isdigit) && is_recording(input))
      return true;
  }
  return false;
}

}  // namespace

LabelFile::LabelFile(const std::string& path, const std::vector<std::string>& inputs) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error("--labels " + path + ": cannot read the file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("--labels " + path + ": not YAML: " + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error("--labels " + path + ": expected a map from input files to categories");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const std::string where = path + ": " + key;
    if (!names_an_input(key, inputs)) fail(where, kv.first, "names none of the inputs");
    entries_[key] = read_entry(kv.second, where);
  }
}

const CaptureLabels* LabelFile::find(const Capture& capture) const {
  const fs::path p(capture.input);
  for (const std::string& key : {capture.id, capture.input, p.filename().string(), p.stem().string()})
    if (const auto it = entries_.find(key); it != entries_.end()) return &it->second;
  return nullptr;
}

}  // namespace gpipm::perception::dataset
