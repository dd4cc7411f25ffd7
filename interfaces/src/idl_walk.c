#include "gpipm_interfaces/idl_walk.h"

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <idl/processor.h>
#include <idl/tree.h>

#include "idl_capture.h"

/* Deeper nesting (modules, sequences, typedefs) is refused rather than walked: a foreign schema must not exhaust the
   stack, and no real IDL comes near it. */
#define MAX_NESTING 200

typedef struct type_pool type_pool_t;
struct type_pool {
  gpipm_idl_type_t type;
  char scope[512];
  type_pool_t* next;
};

typedef struct walk {
  const gpipm_idl_callbacks_t* cb;
  int stopped;
  type_pool_t* pool;  /* the type nodes of the declaration being reported */
} walk_t;

static gpipm_idl_where_t where_of(const void* node, char* buf, size_t size) {
  const idl_location_t* loc = idl_location(node);
  const char* file = loc && loc->first.file ? loc->first.file->name : "<idl>";
  gpipm_idl_where_t where = {buf, loc ? loc->first.line : 0u, loc ? loc->first.column : 0u};
  snprintf(buf, size, "%s:%" PRIu32 ":%" PRIu32, file, where.line, where.column);
  return where;
}

static void fail(walk_t* w, const void* node, const char* message) {
  char buf[512];
  const gpipm_idl_where_t where = where_of(node, buf, sizeof buf);
  if (!w->stopped) w->cb->on_error(w->cb->context, &where, message);
  w->stopped = 1;
}

/* The modules around a node, "a::b"; 0 (and an error) when they nest deeper than MAX_NESTING. */
static int scope_of(walk_t* w, const void* node, char* buf, size_t size) {
  const void* chain[MAX_NESTING];
  size_t n = 0;
  for (const void* p = idl_parent(node); p; p = idl_parent(p)) {
    if (!idl_is_module(p)) continue;
    if (n == MAX_NESTING) { fail(w, node, "modules nested more than 200 levels deep"); return 0; }
    chain[n++] = p;
  }
  buf[0] = '\0';
  for (size_t i = n; i-- > 0;) {
    if (strlen(buf) + strlen(idl_identifier(chain[i])) + 3 > size) {
      fail(w, node, "the scoped name is too long");
      return 0;
    }
    if (buf[0]) strcat(buf, "::");
    strcat(buf, idl_identifier(chain[i]));
  }
  return 1;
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


static gpipm_idl_type_t* new_type(walk_t* w, int kind) {
  type_pool_t* p = calloc(1, sizeof *p);
  if (!p) return NULL;
  p->type.kind = kind;
  p->type.scope = p->scope;
  p->type.name = "";
  p->next = w->pool;
  w->pool = p;
  return &p->type;
}

static void free_types(walk_t* w) {
  while (w->pool) {
    type_pool_t* next = w->pool->next;
    free(w->pool);
    w->pool = next;
  }
}

static int primitive_kind(const void* spec) {
  switch (idl_type(spec)) {
    case IDL_BOOL: return GPIPM_IDL_BOOL;
    case IDL_OCTET: return GPIPM_IDL_OCTET;
    case IDL_CHAR: return GPIPM_IDL_CHAR;
    case IDL_INT8: return GPIPM_IDL_INT8;
    case IDL_UINT8: return GPIPM_IDL_UINT8;
    case IDL_INT16: case IDL_SHORT: return GPIPM_IDL_INT16;
    case IDL_UINT16: case IDL_USHORT: return GPIPM_IDL_UINT16;
    case IDL_INT32: case IDL_LONG: return GPIPM_IDL_INT32;
    case IDL_UINT32: case IDL_ULONG: return GPIPM_IDL_UINT32;
    case IDL_INT64: case IDL_LLONG: return GPIPM_IDL_INT64;
    case IDL_UINT64: case IDL_ULLONG: return GPIPM_IDL_UINT64;
    case IDL_FLOAT: return GPIPM_IDL_FLOAT32;
    case IDL_DOUBLE: return GPIPM_IDL_FLOAT64;
    default: return -1;
  }
}

static const gpipm_idl_type_t* describe(walk_t* w, const void* spec, const void* at, int depth);

/* The dimensions of an array declarator around `inner`, outermost first. */
static const gpipm_idl_type_t* wrap_dimensions(walk_t* w, const idl_declarator_t* decl,
                                               const gpipm_idl_type_t* inner) {
  uint32_t dims[MAX_NESTING];
  size_t n = 0;
  for (const idl_literal_t* d = (const idl_literal_t*)decl->const_expr; d && inner; d = idl_next(d)) {
    if (n == MAX_NESTING) { fail(w, decl, "more than 200 array dimensions"); return NULL; }
    if (d->value.uint32 == 0) { fail(w, decl, "array dimensions must be positive, not 0"); return NULL; }
    dims[n++] = d->value.uint32;
  }
  while (n-- > 0 && inner) {
    gpipm_idl_type_t* a = new_type(w, GPIPM_IDL_ARRAY);
    if (!a) { fail(w, decl, "out of memory"); return NULL; }
    a->bound = dims[n];
    a->element = inner;
    inner = a;
  }
  return inner;
}

static const gpipm_idl_type_t* named(walk_t* w, const void* spec, const void* at, int kind) {
  gpipm_idl_type_t* t = new_type(w, kind);
  if (!t) { fail(w, at, "out of memory"); return NULL; }
  if (!scope_of(w, spec, ((type_pool_t*)t)->scope, sizeof ((type_pool_t*)t)->scope)) return NULL;
  t->name = idl_identifier(spec);
  return t;
}

static const gpipm_idl_type_t* unsupported(walk_t* w, const void* spec, const void* at) {
  if (idl_is_union(spec)) fail(w, at, "unions are not supported");
  else if (idl_type(spec) == IDL_LDOUBLE) fail(w, at, "long double is not supported");
  else fail(w, at, "this type is not supported");
  return NULL;
}

static const gpipm_idl_type_t* describe(walk_t* w, const void* spec, const void* at, int depth) {
  if (depth > MAX_NESTING) { fail(w, at, "types nested more than 200 levels deep"); return NULL; }
  if (idl_is_declarator(spec) && idl_is_typedef(idl_parent(spec))) {  /* follow the typedef, keeping its array */
    const gpipm_idl_type_t* base = describe(w, ((const idl_typedef_t*)idl_parent(spec))->type_spec, at, depth + 1);
    return base && idl_is_array(spec) ? wrap_dimensions(w, spec, base) : base;
  }
  if (idl_is_forward(spec)) {
    const void* def = ((const idl_forward_t*)spec)->type_spec;
    if (!def) { fail(w, at, "uses a type that is declared but never defined"); return NULL; }
    return describe(w, def, at, depth + 1);
  }
  if (idl_is_struct(spec)) return named(w, spec, at, GPIPM_IDL_STRUCT);
  if (idl_is_enum(spec)) return named(w, spec, at, GPIPM_IDL_ENUM);
  const int kind = idl_is_string(spec) ? GPIPM_IDL_STRING
                   : idl_type(spec) == IDL_WSTRING ? GPIPM_IDL_WSTRING
                   : idl_is_sequence(spec) ? GPIPM_IDL_SEQUENCE : primitive_kind(spec);
  if (kind < 0) return unsupported(w, spec, at);
  gpipm_idl_type_t* t = new_type(w, kind);
  if (!t) { fail(w, at, "out of memory"); return NULL; }
  if (kind == GPIPM_IDL_SEQUENCE) {
    t->bound = ((const idl_sequence_t*)spec)->maximum;
    t->element = describe(w, ((const idl_sequence_t*)spec)->type_spec, at, depth + 1);
    if (!t->element) return NULL;
  } else if (kind == GPIPM_IDL_STRING || kind == GPIPM_IDL_WSTRING) {
    t->bound = idl_is_bounded(spec) ? idl_bound(spec) : 0;
  }
  return t;
}

static void walk_member(walk_t* w, const idl_member_t* mem) {
  for (const idl_declarator_t* decl = mem->declarators; decl && !w->stopped; decl = idl_next(decl)) {
    const gpipm_idl_type_t* t = describe(w, mem->type_spec, decl, 0);
    if (t && idl_is_array(decl)) t = wrap_dimensions(w, decl, t);
    char def[1024], buf[512];
    const idl_literal_t* dv = idl_default_value(mem);
    if (dv) literal_text(dv, def, sizeof def);
    const gpipm_idl_member_info_t info = {mem->key.value, mem->optional.value, dv ? def : NULL};
    const gpipm_idl_where_t where = where_of(decl, buf, sizeof buf);
    if (t && w->cb->on_member(w->cb->context, &where, idl_identifier(decl), t, &info)) w->stopped = 1;
    free_types(w);
  }
}

static void walk_struct(walk_t* w, const idl_struct_t* st) {
  char buf[512], scope[512], base_scope[512];
  gpipm_idl_struct_info_t info = {NULL, NULL, GPIPM_IDL_FINAL, st->keylist != NULL};
  if (st->extensibility.value == IDL_APPENDABLE) info.extensibility = GPIPM_IDL_APPENDABLE;
  if (st->extensibility.value == IDL_MUTABLE) info.extensibility = GPIPM_IDL_MUTABLE;
  if (st->inherit_spec) {
    const void* base = idl_unalias(st->inherit_spec->base);
    if (!scope_of(w, base, base_scope, sizeof base_scope)) return;
    info.base_scope = base_scope;
    info.base_name = idl_identifier(base);
  }
  if (!scope_of(w, st, scope, sizeof scope)) return;
  const gpipm_idl_where_t where = where_of(st, buf, sizeof buf);
  const idl_location_t* loc = idl_location(st);
  const char* file = loc && loc->first.file ? loc->first.file->name : "";
  if (w->cb->on_struct(w->cb->context, &where, file, scope, idl_identifier(st), &info)) { w->stopped = 1; return; }
  for (const idl_member_t* m = st->members; m && !w->stopped; m = idl_next(m)) walk_member(w, m);
}

static void walk_enum(walk_t* w, const idl_enum_t* e) {
  char buf[512], scope[512];
  if (!scope_of(w, e, scope, sizeof scope)) return;
  const gpipm_idl_where_t where = where_of(e, buf, sizeof buf);
  const uint32_t bit_bound = e->bit_bound.annotation ? e->bit_bound.value : 32u;
  if (w->cb->on_enum(w->cb->context, &where, scope, idl_identifier(e), bit_bound)) { w->stopped = 1; return; }
  for (const idl_enumerator_t* v = e->enumerators; v && !w->stopped; v = idl_next(v)) {
    const gpipm_idl_where_t at = where_of(v, buf, sizeof buf);
    if (w->cb->on_enumerator(w->cb->context, &at, idl_identifier(v), v->value.value)) w->stopped = 1;
  }
}

static void walk_constant(walk_t* w, const idl_const_t* c, const char* module_name) {
  char scope[512], buf[512], value[1024];
  const gpipm_idl_type_t* t = describe(w, c->type_spec, c, 0);
  if (t && scope_of(w, c, scope, sizeof scope)) {
    const gpipm_idl_where_t where = where_of(c, buf, sizeof buf);
    literal_text(c->const_expr, value, sizeof value);
    if (w->cb->on_constant(w->cb->context, &where, scope, module_name, idl_identifier(c), t, value)) w->stopped = 1;
  }
  free_types(w);
}

static void walk_definitions(walk_t* w, const void* first, const char* module_name) {
  for (const void* d = first; d && !w->stopped; d = idl_next(d)) {
    if (idl_is_module(d)) walk_definitions(w, ((const idl_module_t*)d)->definitions, idl_identifier(d));
    else if (idl_is_typedef(d) || idl_is_forward(d)) continue;  /* resolved where used */
    else if (idl_is_struct(d)) walk_struct(w, d);
    else if (idl_is_enum(d)) walk_enum(w, d);
    else if (idl_is_const(d)) walk_constant(w, d, module_name);
    else if (idl_is_union(d)) fail(w, d, "unions are not supported");
    else fail(w, d, "this declaration is not supported");
  }
}

int gpipm_idl_walk(const struct idl_pstate* pstate, const gpipm_idl_callbacks_t* callbacks) {
  walk_t w = {callbacks, 0, NULL};
  walk_definitions(&w, pstate->root, "");
  free_types(&w);
  return w.stopped;
}
