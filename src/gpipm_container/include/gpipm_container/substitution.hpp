// Launch-file substitutions: $(var name), $(env NAME [default]), $(dirname),
// $(find-pkg-share pkg). Arguments may themselves contain substitutions
// ("$(env $(var which) fallback)") and may be single-quoted to hold spaces ("$(env X 'a b')").
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace gpipm::launch {

// Maps a package name to its share directory ("<prefix>/share/<pkg>"), or nullopt if unknown.
using PathResolver = std::function<std::optional<std::string>(const std::string& package)>;

// The default resolver: the first "<prefix>/share/<package>" directory that exists, over the
// prefixes the component loader searches (gpipm::component_search_prefixes: GPIPM_PREFIX_PATH,
// CMAKE_PREFIX_PATH, COLCON_PREFIX_PATH and its packages, the running program's own prefix).
std::optional<std::string> find_package_share(const std::string& package);

class SubstitutionError : public std::runtime_error {
 public:
  SubstitutionError(const std::string& message, std::size_t offset)
      : std::runtime_error(message), offset_(offset) {}
  // Index in the substituted text of the "$(" that failed.
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

struct SubstitutionContext {
  const std::map<std::string, std::string>* variables = nullptr;  // for $(var ...)
  std::string current_file;  // $(dirname) is its directory, made absolute
  PathResolver resolver;     // for $(find-pkg-share ...); empty: find_package_share
};

// Replaces every substitution in `text`. Throws SubstitutionError for an unknown variable, an
// unset environment variable without default, an unknown package, an unknown substitution
// name, a wrong number of arguments or an unbalanced "$(". Text without "$(" is returned as is
// (a lone ')' is literal).
std::string substitute(const std::string& text, const SubstitutionContext& context);

}  // namespace gpipm::launch
