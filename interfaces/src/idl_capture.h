/* libidl prints its errors and warnings on stderr and has no hook for them; a parse of a text (a schema read at run
   time, where the message belongs in an exception) keeps them instead. */
#ifndef GPIPM_INTERFACES_IDL_CAPTURE_H
#define GPIPM_INTERFACES_IDL_CAPTURE_H

#include <stddef.h>

#include <idl/processor.h>

/* idl_parse_string with stderr sent to `log` (NUL-terminated, cut to size) meanwhile. Parses are serialized; another
   thread writing to stderr during one lands in `log` as well, which is why only text parses do this. */
idl_retcode_t gpipm_idl_parse_capturing(idl_pstate_t* pstate, const char* text, char* log, size_t size);

#endif
