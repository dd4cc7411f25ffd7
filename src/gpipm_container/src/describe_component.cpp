// describe_component PKG::CLASS [NAME:=VALUE ...] [-o FILE]
// Constructs the component once (in the current directory, with the parameters given, for components that need
// some to start) and writes the parameters it declared as its declaration file (gpipm/component_parameters.hpp):
// what a package keeps in component_parameters/<Class>.yaml. Parameters given here are written without a default,
// since the component has none for them that could be shown.
#include <gpipm/component_loader.hpp>
#include <gpipm/component_parameters.hpp>
#include <gpipm/context.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: describe_component PKG::CLASS [NAME:=VALUE ...] [-o FILE]\n"
    "Constructs the component once with the parameters given and writes the parameters it declares (its\n"
    "component_parameters/<Class>.yaml) to FILE, or to stdout.\n";

struct Options {
  std::string class_name, output;
  gpipm::NodeOptions node;
};

// Throws CLI::ParseError naming the argument for a usage error; nullopt after --help.
std::optional<Options> parse_options(int argc, char** argv) {
  CLI::App app("describe_component");
  app.set_help_flag();
  bool help = false;
  Options o;
  std::vector<std::string> assignments;
  app.add_flag("-h,--help", help);
  app.add_option("class", o.class_name);
  app.add_option("parameters", assignments);
  app.add_option("-o,--output", o.output);
  app.parse(argc, argv);
  if (help) return std::nullopt;
  if (o.class_name.find("::") == std::string::npos)
    throw CLI::ValidationError("PKG::CLASS", "'" + o.class_name + "' is not of the form PKG::CLASS");
  for (const std::string& a : assignments) {
    const auto assign = a.find(":=");
    if (assign == std::string::npos) throw CLI::ExtrasError({a});
    o.node.parameter(a.substr(0, assign), gpipm::parse_parameter_value(a.substr(assign + 2)));
  }
  return o;
}

// What the constructed component declared; a parameter given here has no default to show.
gpipm::ComponentParameters declared_parameters(gpipm::Node& node, const std::string& class_name,
                                               const gpipm::NodeOptions& options) {
  gpipm::ComponentParameters declared;
  declared.class_name = class_name;
  declared.node_name = node.get_name();
  for (const gpipm::ParameterDescriptor& d : node.parameters().list()) {
    gpipm::DeclaredParameter p;
    p.name = d.name;
    p.type = d.type;
    p.description = d.description;
    p.read_only = d.read_only;
    const bool given = std::any_of(options.parameter_overrides.begin(), options.parameter_overrides.end(),
                                   [&](const gpipm::ParameterOverride& o) { return o.name == d.name; });
    if (!given) p.default_value = node.parameters().get(d.name);
    declared.parameters.push_back(std::move(p));
  }
  return declared;
}

int describe(Options o) {
  const gpipm::ComponentInfo info = gpipm::find_component(o.class_name.substr(0, o.class_name.find("::")), o.class_name);
  o.node.context = gpipm::Context::default_context();
  o.node.start_parameter_services = false;
  o.node.publish_logs = false;
  gpipm::ComponentLibrary library(info.library_path);
  auto node = library.create(o.class_name, o.node);
  const std::string text = gpipm::to_yaml(declared_parameters(*node, o.class_name, o.node));
  node.reset();
  if (o.output.empty()) {
    std::cout << text;
    return 0;
  }
  std::ofstream out(o.output);
  out << text;
  if (!out.flush()) {
    std::cerr << "describe_component: cannot write " << o.output << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<Options> options;
  try {
    options = parse_options(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::cerr << "describe_component: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {  // a NAME:=VALUE whose value does not parse
    std::cerr << "describe_component: " << e.what() << "\n";
    return 2;
  }
  if (!options) {
    std::cout << kUsage;
    return 0;
  }
  try {
    return describe(std::move(*options));
  } catch (const std::exception& e) {
    std::cerr << "describe_component: " << e.what() << "\n";
    return 1;
  }
}
