#pragma once
// The component ABI. A component is a class deriving from gpipm::Node with a constructor
// `explicit Class(const gpipm::NodeOptions&)`. Its library exports one C entry point, gpipm_component_table(),
// listing its factories; the CMake function gpipm_register_component(target "pkg::Class") generates that entry
// point and installs the index file share/<pkg>/components/<target> that the container searches.
//
//   // in the component's .cpp:
//   GPIPM_REGISTER_COMPONENT(my_pkg, MyComponent)
#include <cstdint>
#include <memory>

#include "gpipm/node.hpp"

#define GPIPM_COMPONENT_ABI_VERSION 1u

extern "C" {
struct gpipm_component_entry {
  const char* class_name;                          // "pkg::Class"
  gpipm::Node* (*create)(const gpipm::NodeOptions*);  // new component; throws what the constructor throws
};
struct gpipm_component_table_t {
  uint32_t abi_version;
  uint32_t count;
  const gpipm_component_entry* entries;
};
}

#define GPIPM_REGISTER_COMPONENT(Package, Class) GPIPM_REGISTER_COMPONENT_AS(Package, Class, Package::Class)

// For a component whose C++ type is not Package::Class, e.g. because the package's algorithm class already has
// that name: registers `Type` (a Node subclass) under the name Package::Class.
#define GPIPM_REGISTER_COMPONENT_AS(Package, Class, Type)                                                   \
  extern "C" gpipm::Node* gpipm_component_create__##Package##__##Class(const gpipm::NodeOptions* options) { \
    return new Type(*options);                                                                             \
  }
