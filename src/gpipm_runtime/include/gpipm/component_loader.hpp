#pragma once
// Finds components by "pkg::Class" in the installed index (never by an arbitrary path) and creates them.
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm/component.hpp"

namespace gpipm {

class ComponentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ComponentInfo {
  std::string package;       // "gpipm_perception"
  std::string class_name;    // "gpipm_perception::PcdPublisher"
  std::string library_path;  // absolute
  std::string index_file;    // where it was listed
};

// Install prefixes searched, in order: GPIPM_PREFIX_PATH, CMAKE_PREFIX_PATH, COLCON_PREFIX_PATH (and its
// package subfolders), then the prefix of the running executable.
std::vector<std::string> component_search_prefixes();
std::vector<ComponentInfo> find_all_components();
// Throws ComponentError naming the package and class and listing what the package does provide.
ComponentInfo find_component(const std::string& package, const std::string& class_name);

// An opened component library (kept loaded for the life of the process: unloading code that may still have
// threads or static objects alive is the classic crash of plugin loaders).
class ComponentLibrary {
 public:
  explicit ComponentLibrary(const std::string& path);
  ~ComponentLibrary();
  ComponentLibrary(const ComponentLibrary&) = delete;
  ComponentLibrary& operator=(const ComponentLibrary&) = delete;
  std::vector<std::string> class_names() const;
  std::unique_ptr<Node> create(const std::string& class_name, const NodeOptions& options) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  void* handle_ = nullptr;
  const gpipm_component_table_t* table_ = nullptr;
};

class ComponentLoader {
 public:
  // Finds, opens (once per library) and constructs. Throws ComponentError with the reason (unknown name,
  // library that fails to open, missing entry point, ABI mismatch) or whatever the constructor threw.
  std::unique_ptr<Node> create(const ComponentInfo& info, const NodeOptions& options);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<ComponentLibrary>> libraries_;
};

}  // namespace gpipm
