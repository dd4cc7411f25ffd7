/* What the plugin's C entry point calls: build the type model of the parsed tree and write the C++ layer under
   output_dir. Errors are printed as file:line:column; returns 0 on success, -1 otherwise. */
#ifndef GPIPM_IDLC_GENERATE_H
#define GPIPM_IDLC_GENERATE_H

#ifdef __cplusplus
extern "C" {
#endif

struct idl_pstate;
int gpipm_idlc_generate(const struct idl_pstate* pstate, const char* output_dir);

#ifdef __cplusplus
}
#endif

#endif
