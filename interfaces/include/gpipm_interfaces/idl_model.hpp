#ifndef GPIPM_INTERFACES__IDL_MODEL_HPP_
#define GPIPM_INTERFACES__IDL_MODEL_HPP_

// The code generator's view of the IDL front end: the structs of a tree that Cyclone's libidl parsed (idlc hands one
// to its generator plugins; idl_parse_string makes one from a schema text) as type_model.hpp messages. The walk
// (idl_walk.h) reports all of IDL that gpipm_bag reads from foreign schemas; the refusals below are made here.
//
// Accepted: structs inside exactly two modules (`module sensor_msgs { module msg { struct X {...}; }; };`, the
// layout rosidl gives ROS 2 IDL) or inside four with a `dds_` module and a trailing underscore
// (`sensor_msgs::msg::dds_::X_`, as rmw's DDS IDL names them), members of the IDL base types, (w)string, bounded or
// not, sequences (bounded or not) and one-dimensional arrays of those or of structs, typedefs of them, `@default`,
// and constants in a module named `<Struct>_Constants` beside the struct. Anything else (unions, enums, maps,
// keys, inheritance, ...) is an IdlModelError naming file:line:column.

#include <stdexcept>
#include <vector>

#include "gpipm_interfaces/type_model.hpp"

struct idl_pstate;  // libidl (idl/processor.h)

namespace gpipm_interfaces::model {

class IdlModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Every struct of the tree, each after the structs it uses.
std::vector<Message> messages_from_idl(const idl_pstate* pstate);

// Parses a self-contained IDL text (no #include), as MCAP's omgidl schemas are. `what` names it in errors.
std::vector<Message> messages_from_idl_text(const std::string& text, const std::string& what);

}  // namespace gpipm_interfaces::model

#endif  // GPIPM_INTERFACES__IDL_MODEL_HPP_
