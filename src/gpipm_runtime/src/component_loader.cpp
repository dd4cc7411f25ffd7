#include "gpipm/component_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gpipm {

namespace fs = std::filesystem;

namespace {

void split_paths(const char* value, std::vector<std::string>& out) {
  if (value == nullptr) return;
  std::stringstream ss(value);
  std::string item;
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.push_back(item);
}

}  // namespace

std::vector<std::string> component_search_prefixes() {
  std::vector<std::string> prefixes;
  split_paths(std::getenv("GPIPM_PREFIX_PATH"), prefixes);
  split_paths(std::getenv("CMAKE_PREFIX_PATH"), prefixes);
  std::vector<std::string> colcon;
  split_paths(std::getenv("COLCON_PREFIX_PATH"), colcon);
  std::error_code ec;
  for (const auto& base : colcon) {
    prefixes.push_back(base);  // merged install
    for (const auto& entry : fs::directory_iterator(base, ec))
      if (entry.is_directory()) prefixes.push_back(entry.path().string());  // isolated install
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) prefixes.push_back(exe.parent_path().parent_path().string());
  std::vector<std::string> unique;
  for (auto& p : prefixes) {
    const std::string canon = fs::weakly_canonical(p, ec).string();
    if (std::find(unique.begin(), unique.end(), canon) == unique.end()) unique.push_back(canon);
  }
  return unique;
}

std::vector<ComponentInfo> find_all_components() {
  std::vector<ComponentInfo> found;
  std::error_code ec;
  for (const auto& prefix : component_search_prefixes()) {
    const fs::path share = fs::path(prefix) / "share";
    if (!fs::is_directory(share, ec)) continue;
    for (const auto& pkg : fs::directory_iterator(share, ec)) {
      const fs::path dir = pkg.path() / "components";
      if (!fs::is_directory(dir, ec)) continue;
      for (const auto& index : fs::directory_iterator(dir, ec)) {
        std::ifstream in(index.path());
        std::string cls, lib;
        while (in >> cls >> lib) {
          const bool seen = std::any_of(found.begin(), found.end(), [&](const ComponentInfo& c) {
            return c.class_name == cls && c.package == pkg.path().filename().string();
          });
          if (seen) continue;  // earlier prefixes win (overlays)
          found.push_back({pkg.path().filename().string(), cls, (fs::path(prefix) / lib).string(),
                           index.path().string()});
        }
      }
    }
  }
  return found;
}

ComponentInfo find_component(const std::string& package, const std::string& class_name) {
  const auto all = find_all_components();
  std::string offered;
  for (const auto& c : all) {
    if (c.package != package) continue;
    if (c.class_name == class_name) return c;
    offered += (offered.empty() ? "" : ", ") + c.class_name;
  }
  std::string why = "component '" + class_name + "' not found in package '" + package + "'";
  if (!offered.empty()) {
    why += " (it provides: " + offered + ")";
  } else {
    why += " (no install prefix has a component index for that package; searched the " +
           std::to_string(component_search_prefixes().size()) +
           " prefixes of GPIPM_PREFIX_PATH, CMAKE_PREFIX_PATH and COLCON_PREFIX_PATH: is its workspace built and "
           "its install/setup.bash sourced?)";
  }
  throw ComponentError(why);
}

ComponentLibrary::ComponentLibrary(const std::string& path) : path_(path) {
  handle_ = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (handle_ == nullptr) throw ComponentError("cannot load component library '" + path + "': " + ::dlerror());
  using TableFn = const gpipm_component_table_t* (*)();
  auto fn = reinterpret_cast<TableFn>(::dlsym(handle_, "gpipm_component_table"));
  if (fn == nullptr) {
    ::dlclose(handle_);
    throw ComponentError("library '" + path + "' has no gpipm_component_table entry point");
  }
  table_ = fn();
  if (table_ == nullptr || table_->abi_version != GPIPM_COMPONENT_ABI_VERSION) {
    ::dlclose(handle_);
    throw ComponentError("library '" + path + "' was built for component ABI " +
                         (table_ ? std::to_string(table_->abi_version) : std::string("?")) + ", this container uses " +
                         std::to_string(GPIPM_COMPONENT_ABI_VERSION));
  }
}

ComponentLibrary::~ComponentLibrary() {
  if (handle_ != nullptr) ::dlclose(handle_);  // RTLD_NODELETE keeps the code mapped
}

std::vector<std::string> ComponentLibrary::class_names() const {
  std::vector<std::string> names;
  for (uint32_t i = 0; i < table_->count; ++i) names.emplace_back(table_->entries[i].class_name);
  return names;
}

std::unique_ptr<Node> ComponentLibrary::create(const std::string& class_name, const NodeOptions& options) const {
  for (uint32_t i = 0; i < table_->count; ++i)
    if (class_name == table_->entries[i].class_name) return std::unique_ptr<Node>(table_->entries[i].create(&options));
  std::string names;
  for (const auto& n : class_names()) names += (names.empty() ? "" : ", ") + n;
  throw ComponentError("library '" + path_ + "' does not export '" + class_name + "' (it exports: " + names + ")");
}

std::unique_ptr<Node> ComponentLoader::create(const ComponentInfo& info, const NodeOptions& options) {
  std::shared_ptr<ComponentLibrary> lib;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = libraries_[info.library_path];
    if (!slot) slot = std::make_shared<ComponentLibrary>(info.library_path);
    lib = slot;
  }
  return lib->create(info.class_name, options);
}

}  // namespace gpipm
