#pragma once
// Writes the C++ layer of a set of messages:
//   include/<pkg>/<kind>/<snake>.hpp                        what users include: the struct and its type support
//   include/<pkg>/<kind>/detail/<snake>__struct.hpp         the DDS-free struct, constants, ==
//   include/<pkg>/<kind>/detail/<snake>__type_support.hpp   MessageTraits (CDR), write_yaml / to_yaml
//   src/<pkg>/<kind>/<snake>.cpp                            their definitions
//   src/type_registry.cpp                                   every type by name, with its schema texts
//   share/<pkg>/<kind>/<Name>.msg                           the ROS 2 definition, for rosidl and `ros2 interface`
#include <string>
#include <vector>

#include "gpipm_interfaces/type_model.hpp"

namespace gpipm_idlc {

// Throws std::runtime_error when a file cannot be written or a message cannot be expressed in C++.
void generate_cpp(const std::vector<gpipm_interfaces::model::Message>& messages, const std::string& output_dir);

}  // namespace gpipm_idlc
