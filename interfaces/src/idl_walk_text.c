/* gpipm_idl_walk_text: a schema text (MCAP omgidl, or our own omgidl_schema) through libidl and the walk. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <idl/processor.h>
#include <idl/tree.h>

#include "gpipm_interfaces/idl_walk.h"
#include "idl_capture.h"

/* What libidl names the text in its messages and locations. */
#define TEXT_NAME "<idl>"
#define LINE_DIRECTIVE "#line 1 \"" TEXT_NAME "\"\n"

/* A copy with each line that starts with '#' blanked: there is no preprocessor for a text (its #include names the
   types the text already holds), and the blanks keep libidl's line and column numbers those of the text. It starts
   with a #line directive: libidl 0.10's idl_parse_string crashes on a warning (an unknown annotation) in a text
   without a file name. */
static char* without_directives(const char* text) {
  const size_t prefix = strlen(LINE_DIRECTIVE);
  char* copy = malloc(prefix + strlen(text) + 1);
  if (!copy) return NULL;
  memcpy(copy, LINE_DIRECTIVE, prefix);
  strcpy(copy + prefix, text);
  int line_start = 1;
  for (char* c = copy + prefix; *c; ++c) {
    if (line_start && *c == '#')
      while (*c && *c != '\n') *c++ = ' ';
    if (!*c) break;
    if (*c == '\n') line_start = 1;
    else if (*c != ' ' && *c != '\t' && *c != '\r') line_start = 0;
  }
  return copy;
}

/* libidl's first "<idl>:line:column: message". */
static const char* parse_error(const char* log, unsigned* line, unsigned* column) {
  int consumed = 0;
  const size_t name = strlen(TEXT_NAME ":");
  for (const char* l = log; *l; l = strchr(l, '\n') ? strchr(l, '\n') + 1 : l + strlen(l)) {
    if (strncmp(l, TEXT_NAME ":", name) == 0 && sscanf(l + name, "%u:%u: %n", line, column, &consumed) == 2 &&
        consumed > 0)
      return l + name + consumed;
  }
  *line = *column = 0;
  return "the IDL does not parse";
}

static void report_parse_error(const gpipm_idl_callbacks_t* cb, const char* log) {
  unsigned line = 0, column = 0;
  const char* message = parse_error(log, &line, &column);
  char text[1024], where_text[64];
  snprintf(text, sizeof text, "%.*s", (int)strcspn(message, "\n"), message);
  snprintf(where_text, sizeof where_text, TEXT_NAME ":%u:%u", line, column);
  const gpipm_idl_where_t where = {where_text, line, column};
  cb->on_error(cb->context, &where, text);
}

/* libidl 0.10 reads `>>` as a shift even where it closes two templates (`sequence<sequence<long>> x;`). Where the
   syntax error is at such a `>>` beside a blank, it becomes `> >` in place (the same length, so every line and
   column stays the text's); returns 0 when the error is something else. */
static int split_closing_pair(char* source, const char* log) {
  unsigned line = 0, column = 0;
  parse_error(log, &line, &column);
  char* c = source + strlen(LINE_DIRECTIVE);
  for (unsigned l = 1; l < line && *c; ++c)
    if (*c == '\n') ++l;
  for (unsigned k = 1; k < column && *c && *c != '\n'; ++k) ++c;
  if (line == 0 || c[0] != '>' || c[1] != '>') return 0;
  if (c[2] == ' ' || c[2] == '\t') { c[1] = ' '; c[2] = '>'; return 1; }
  if (c > source && (c[-1] == ' ' || c[-1] == '\t')) { c[-1] = '>'; c[0] = ' '; return 1; }
  return 0;
}

/* One parse of the prepared text; 0 when it parsed and was walked, else what to report is in log. */
static int parse_and_walk(const char* source, const gpipm_idl_callbacks_t* callbacks, char* log, size_t size,
                          int* walked) {
  idl_pstate_t* pstate = NULL;
  /* as idlc parses: case-sensitive, annotations, and IDL 4 types (int8..uint64) */
  const uint32_t flags = IDL_FLAG_CASE_SENSITIVE | IDL_FLAG_ANNOTATIONS | IDL_FLAG_EXTENDED_DATA_TYPES;
  if (idl_create_pstate(flags, NULL, &pstate) != IDL_RETCODE_OK) {
    snprintf(log, size, "out of memory");
    return -1;
  }
  /* Unannotated structs are final, as idlc -x final builds our types; warnings (an unknown annotation, which is
     skipped) are not errors of a schema read at run time. */
  static const idl_warning_t quiet[] = {IDL_WARN_GENERIC, IDL_WARN_IMPLICIT_EXTENSIBILITY,
                                        IDL_WARN_EXTRA_TOKEN_DIRECTIVE, IDL_WARN_UNKNOWN_ESCAPE_SEQ,
                                        IDL_WARN_INHERIT_APPENDABLE, IDL_WARN_ENUM_CONSECUTIVE,
                                        IDL_WARN_UNSUPPORTED_ANNOTATIONS};
  pstate->config.default_extensibility = IDL_FINAL;
  pstate->config.disable_warnings = quiet;
  pstate->config.n_disable_warnings = sizeof quiet / sizeof quiet[0];
  int result = -1;
  if (gpipm_idl_parse_capturing(pstate, source, log, size) == IDL_RETCODE_OK) {
    *walked = 1;
    result = gpipm_idl_walk(pstate, callbacks);
  }
  idl_delete_pstate(pstate);
  return result;
}

int gpipm_idl_walk_text(const char* text, const gpipm_idl_callbacks_t* callbacks) {
  char* source = without_directives(text);
  if (!source) {
    const gpipm_idl_where_t where = {"<idl>:0:0", 0, 0};
    callbacks->on_error(callbacks->context, &where, "out of memory");
    return -1;
  }
  char log[4096];
  int walked = 0, result = parse_and_walk(source, callbacks, log, sizeof log, &walked);
  while (!walked && split_closing_pair(source, log)) result = parse_and_walk(source, callbacks, log, sizeof log, &walked);
  if (!walked) report_parse_error(callbacks, log);
  free(source);
  return result;
}
