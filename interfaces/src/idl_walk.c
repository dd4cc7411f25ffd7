#include "idl_walk.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include <idl/processor.h>
#include <idl/tree.h>

typedef struct walk {
  const gpipm_idl_callbacks_t* cb;
  int stopped;
} walk_t;

static void where_of(const void* node, char* buf, size_t size) {
  const idl_location_t* loc = idl_location(node);
  const char* file = loc && loc->first.file ? loc->first.file->name : "<idl>";
  snprintf(buf, size, "%s:%" PRIu32 ":%" PRIu32, file, loc ? loc->first.line : 0u, loc ? loc->first.column : 0u);
}

static void fail(walk_t* w, const void* node, const char* message) {
  char where[512];
  where_of(node, where, sizeof where);
  w->cb->on_error(w->cb->context, where, message);
  w->stopped = 1;
}

/* The modules around a node, "a::b". */
static void scope_of(const void* node, char* buf, size_t size) {
  const void* chain[16];
  size_t n = 0;
  for (const void* p = idl_parent(node); p && n < 16; p = idl_parent(p))
    if (idl_is_module(p)) chain[n++] = p;
  buf[0] = '\0';
  for (size_t i = n; i-- > 0;) {
    if (buf[0]) strncat(buf, "::", size - strlen(buf) - 1);
    strncat(buf, idl_identifier(chain[i]), size - strlen(buf) - 1);
  }
}

static void literal_text(const void* literal, char* buf, size_t size) {
  const idl_literal_t* lit = literal;
  switch (idl_type(literal)) {
    case IDL_BOOL: snprintf(buf, size, "%s", lit->value.bln ? "true" : "false"); break;
    case IDL_INT8: snprintf(buf, size, "%d", (int)lit->value.int8); break;
    case IDL_UINT8: case IDL_OCTET: snprintf(buf, size, "%u", (unsigned)lit->value.uint8); break;
    case IDL_INT16: case IDL_SHORT: snprintf(buf, size, "%d", (int)lit->value.int16); break;
    case IDL_UINT16: case IDL_USHORT: snprintf(buf, size, "%u", (unsigned)lit->value.uint16); break;
    case IDL_INT32: case IDL_LONG: snprintf(buf, size, "%" PRId32, lit->value.int32); break;
    case IDL_UINT32: case IDL_ULONG: snprintf(buf, size, "%" PRIu32 "U", lit->value.uint32); break;
    case IDL_INT64: case IDL_LLONG:
      if (lit->value.int64 == INT64_MIN) snprintf(buf, size, "(-9223372036854775807LL - 1)");
      else snprintf(buf, size, "%" PRId64 "LL", lit->value.int64);
      break;
    case IDL_UINT64: case IDL_ULLONG: snprintf(buf, size, "%" PRIu64 "ULL", lit->value.uint64); break;
    case IDL_FLOAT: {
      snprintf(buf, size, "%.9g", (double)lit->value.flt);
      if (!strpbrk(buf, ".eEn")) strncat(buf, ".0", size - strlen(buf) - 1);
      strncat(buf, "f", size - strlen(buf) - 1);
      break;
    }
    case IDL_DOUBLE:
      snprintf(buf, size, "%.17g", lit->value.dbl);
      if (!strpbrk(buf, ".eEn")) strncat(buf, ".0", size - strlen(buf) - 1);
      break;
    case IDL_CHAR: snprintf(buf, size, "%d", (int)lit->value.chr); break;
    case IDL_STRING: {
      size_t o = 0;
      if (o + 1 < size) buf[o++] = '"';
      for (const char* c = lit->value.str; *c && o + 5 < size; ++c) {
        const unsigned char u = (unsigned char)*c;
        if (*c == '"' || *c == '\\') { buf[o++] = '\\'; buf[o++] = *c; }
        else if (u < 0x20 || u == 0x7f) o += (size_t)snprintf(buf + o, size - o, "\\%03o", u);
        else buf[o++] = *c;
      }
      if (o + 1 < size) buf[o++] = '"';
      buf[o] = '\0';
      break;
    }
    default: snprintf(buf, size, "?"); break;
  }
}

/* A type spec (not a sequence) as a gpipm_idl_type; returns 0 and reports an error when it has no ROS 2 form. */
static int type_of(walk_t* w, const void* spec, const void* for_node, gpipm_idl_type_t* t, char* scope_buf,
                   size_t scope_size) {
  spec = idl_unalias(spec);
  memset(t, 0, sizeof *t);
  if (idl_is_struct(spec)) {
    t->kind = GPIPM_IDL_STRUCT;
    scope_of(spec, scope_buf, scope_size);
    t->struct_scope = scope_buf;
    t->struct_name = idl_identifier(spec);
    return 1;
  }
  if (idl_is_string(spec)) {
    t->kind = GPIPM_IDL_STRING;
    t->string_bound = idl_is_bounded(spec) ? idl_bound(spec) : 0;
    return 1;
  }
  switch (idl_type(spec)) {
    case IDL_WSTRING: t->kind = GPIPM_IDL_WSTRING; t->string_bound = idl_is_bounded(spec) ? idl_bound(spec) : 0; return 1;
    case IDL_BOOL: t->kind = GPIPM_IDL_BOOL; return 1;
    case IDL_OCTET: t->kind = GPIPM_IDL_OCTET; return 1;
    case IDL_CHAR: t->kind = GPIPM_IDL_CHAR; return 1;
    case IDL_INT8: t->kind = GPIPM_IDL_INT8; return 1;
    case IDL_UINT8: t->kind = GPIPM_IDL_UINT8; return 1;
    case IDL_INT16: case IDL_SHORT: t->kind = GPIPM_IDL_INT16; return 1;
    case IDL_UINT16: case IDL_USHORT: t->kind = GPIPM_IDL_UINT16; return 1;
    case IDL_INT32: case IDL_LONG: t->kind = GPIPM_IDL_INT32; return 1;
    case IDL_UINT32: case IDL_ULONG: t->kind = GPIPM_IDL_UINT32; return 1;
    case IDL_INT64: case IDL_LLONG: t->kind = GPIPM_IDL_INT64; return 1;
    case IDL_UINT64: case IDL_ULLONG: t->kind = GPIPM_IDL_UINT64; return 1;
    case IDL_FLOAT: t->kind = GPIPM_IDL_FLOAT32; return 1;
    case IDL_DOUBLE: t->kind = GPIPM_IDL_FLOAT64; return 1;
    default: break;
  }
  if (idl_is_sequence(spec)) fail(w, for_node, "a sequence of sequences has no ROS 2 form; wrap the inner one in a struct");
  else if (idl_is_enum(spec)) fail(w, for_node, "enums are not supported; use integer constants in a <Struct>_Constants module");
  else if (idl_is_union(spec)) fail(w, for_node, "unions are not supported");
  else if (idl_type(spec) == IDL_LDOUBLE) fail(w, for_node, "long double has no ROS 2 form");
  else fail(w, for_node, "this type has no ROS 2 form");
  return 0;
}

static void walk_member(walk_t* w, const idl_member_t* mem) {
  if (mem->key.value) { fail(w, mem, "keys are not supported: ROS 2 messages are keyless"); return; }
  if (mem->optional.value) { fail(w, mem, "@optional members have no ROS 2 form"); return; }
  for (const idl_declarator_t* decl = mem->declarators; decl && !w->stopped; decl = idl_next(decl)) {
    const void* spec = idl_unalias(mem->type_spec);
    int container = GPIPM_IDL_SINGLE;
    uint32_t size = 0;
    gpipm_idl_type_t t;
    char scope[512];
    if (idl_is_sequence(spec)) {
      const idl_sequence_t* seq = spec;
      container = GPIPM_IDL_SEQUENCE;
      size = seq->maximum;
      spec = seq->type_spec;
    }
    if (!type_of(w, spec, decl, &t, scope, sizeof scope)) return;
    if (idl_is_array(decl)) {
      if (idl_next(decl->const_expr)) { fail(w, decl, "multi-dimensional arrays have no ROS 2 form"); return; }
      if (container == GPIPM_IDL_SEQUENCE) { fail(w, decl, "an array of sequences has no ROS 2 form"); return; }
      container = GPIPM_IDL_ARRAY;
      size = ((const idl_literal_t*)decl->const_expr)->value.uint32;
    }
    char def[1024];
    const idl_literal_t* dv = idl_default_value(mem);
    if (dv) {
      if (container != GPIPM_IDL_SINGLE) { fail(w, decl, "@default on an array or sequence is not supported"); return; }
      literal_text(dv, def, sizeof def);
    }
    char where[512];
    where_of(decl, where, sizeof where);
    if (w->cb->on_field(w->cb->context, where, idl_identifier(decl), &t, container, size, dv ? def : NULL))
      w->stopped = 1;
  }
}

static void walk_struct(walk_t* w, const idl_struct_t* st) {
  if (st->inherit_spec) { fail(w, st, "struct inheritance has no ROS 2 form"); return; }
  if (st->keylist) { fail(w, st, "keys are not supported: ROS 2 messages are keyless"); return; }
  char where[512], scope[512];
  where_of(st, where, sizeof where);
  scope_of(st, scope, sizeof scope);
  const idl_location_t* loc = idl_location(st);
  const char* file = loc && loc->first.file ? loc->first.file->name : "";
  if (w->cb->on_struct(w->cb->context, where, file, scope, idl_identifier(st))) { w->stopped = 1; return; }
  for (const idl_member_t* m = st->members; m && !w->stopped; m = idl_next(m)) walk_member(w, m);
}

static void walk_constant(walk_t* w, const idl_const_t* c, const char* module_name) {
  gpipm_idl_type_t t;
  char type_scope[512], scope[512], where[512], value[1024];
  if (!type_of(w, c->type_spec, c, &t, type_scope, sizeof type_scope)) return;
  scope_of(c, scope, sizeof scope);
  where_of(c, where, sizeof where);
  literal_text(c->const_expr, value, sizeof value);
  if (w->cb->on_constant(w->cb->context, where, scope, module_name, idl_identifier(c), &t, value)) w->stopped = 1;
}

static void walk_definitions(walk_t* w, const void* first, int inside_module, const char* module_name) {
  for (const void* d = first; d && !w->stopped; d = idl_next(d)) {
    if (idl_is_module(d)) walk_definitions(w, ((const idl_module_t*)d)->definitions, 1, idl_identifier(d));
    else if (idl_is_typedef(d) || idl_is_forward(d)) continue;  /* resolved where used */
    else if (!inside_module) fail(w, d, "declarations belong inside module pkg { module msg { ... }; };");
    else if (idl_is_struct(d)) walk_struct(w, d);
    else if (idl_is_const(d)) walk_constant(w, d, module_name);
    else if (idl_is_enum(d)) fail(w, d, "enums are not supported; use integer constants in a <Struct>_Constants module");
    else if (idl_is_union(d)) fail(w, d, "unions are not supported");
    else fail(w, d, "this declaration has no ROS 2 form");
  }
}

int gpipm_idl_walk(const struct idl_pstate* pstate, const gpipm_idl_callbacks_t* callbacks) {
  walk_t w = {callbacks, 0};
  walk_definitions(&w, pstate->root, 0, "");
  return w.stopped;
}

int gpipm_idl_walk_text(const char* text, const gpipm_idl_callbacks_t* callbacks) {
  idl_pstate_t* pstate = NULL;
  /* as idlc parses: case-sensitive, annotations, and IDL 4 types (int8..uint64) */
  const uint32_t flags = IDL_FLAG_CASE_SENSITIVE | IDL_FLAG_ANNOTATIONS | IDL_FLAG_EXTENDED_DATA_TYPES;
  if (idl_create_pstate(flags, NULL, &pstate) != IDL_RETCODE_OK) return -1;
  int result = -1;
  if (idl_parse_string(pstate, text) == IDL_RETCODE_OK) result = gpipm_idl_walk(pstate, callbacks);
  idl_delete_pstate(pstate);
  return result;
}
