#include "generate.h"

#include <cstdio>
#include <exception>

#include "cpp_generator.hpp"
#include "gpipm_interfaces/idl_model.hpp"

extern "C" int gpipm_idlc_generate(const struct idl_pstate* pstate, const char* output_dir) {
  try {
    gpipm_idlc::generate_cpp(gpipm_interfaces::model::messages_from_idl(pstate), output_dir);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return -1;
  }
}
