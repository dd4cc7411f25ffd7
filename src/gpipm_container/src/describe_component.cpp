// describe_component PKG::CLASS [NAME:=VALUE ...] [-o FILE]
// Constructs the component once (in the current directory, with the parameters given, for components that need
// some to start) and writes the parameters it declared as its declaration file (gpipm/component_parameters.hpp):
// what a package keeps in component_parameters/<Class>.yaml. Parameters given here are written without a default,
// since the component has none for them that could be shown.
#include <gpipm/component_loader.hpp>
#include <gpipm/component_parameters.hpp>
#include <gpipm/context.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>

namespace {

int describe(int argc, char** argv) {
  std::string class_name, output;
  gpipm::NodeOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto assign = arg.find(":=");
    if (arg == "-o" && i + 1 < argc) {
      output = argv[++i];
    } else if (assign != std::string::npos) {
      options.parameter(arg.substr(0, assign), gpipm::parse_parameter_value(arg.substr(assign + 2)));
    } else if (class_name.empty()) {
      class_name = arg;
    } else {
      std::cerr << "describe_component: unexpected argument '" << arg << "'\n";
      return 2;
    }
  }
  const auto colon = class_name.find("::");
  if (colon == std::string::npos) {
    std::cerr << "usage: describe_component PKG::CLASS [NAME:=VALUE ...] [-o FILE]\n";
    return 2;
  }
  const gpipm::ComponentInfo info = gpipm::find_component(class_name.substr(0, colon), class_name);
  options.context = gpipm::Context::default_context();
  options.start_parameter_services = false;
  options.publish_logs = false;
  gpipm::ComponentLibrary library(info.library_path);
  auto node = library.create(class_name, options);

  gpipm::ComponentParameters declared;
  declared.class_name = class_name;
  declared.node_name = node->get_name();
  for (const gpipm::ParameterDescriptor& d : node->parameters().list()) {
    gpipm::DeclaredParameter p;
    p.name = d.name;
    p.type = d.type;
    p.description = d.description;
    p.read_only = d.read_only;
    const bool given = std::any_of(options.parameter_overrides.begin(), options.parameter_overrides.end(),
                                   [&](const gpipm::ParameterOverride& o) { return o.name == d.name; });
    if (!given) p.default_value = node->parameters().get(d.name);
    declared.parameters.push_back(std::move(p));
  }
  node.reset();
  const std::string text = gpipm::to_yaml(declared);
  if (output.empty()) {
    std::cout << text;
    return 0;
  }
  std::ofstream out(output);
  out << text;
  if (!out.flush()) {
    std::cerr << "describe_component: cannot write " << output << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return describe(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "describe_component: " << e.what() << "\n";
    return 1;
  }
}
