/* The idlc generator plugin of gpipm_interfaces: `idlc -l <path>/libgpipm_idlc_cpp.so -o OUT all.idl` writes the
   C++ layer of every struct that the file, and what it includes, defines (cpp_generator.hpp). In C because
   idlc's headers are; the work is done in C++ behind gpipm_idlc_generate. */
#include <idlc/generator.h>

#include "generate.h"

__attribute__((visibility("default"))) int generate(const idl_pstate_t* pstate, const idlc_generator_config_t* config) {
  return gpipm_idlc_generate(pstate, config && config->output_dir ? config->output_dir : ".");
}
