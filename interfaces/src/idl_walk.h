/* The part of the IDL front end that touches libidl's tree, in C: libidl's headers are not valid C++. It walks a
   parsed tree and reports each struct, member and constant through callbacks, with types already resolved
   (typedefs followed, struct references as scoped names). idl_model.cpp builds the type model from them. */
#ifndef GPIPM_INTERFACES_IDL_WALK_H
#define GPIPM_INTERFACES_IDL_WALK_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

struct idl_pstate;

/* Kinds, as gpipm_interfaces::model::Primitive numbers them. */
enum gpipm_idl_kind {
  GPIPM_IDL_BOOL, GPIPM_IDL_OCTET, GPIPM_IDL_CHAR, GPIPM_IDL_INT8, GPIPM_IDL_UINT8, GPIPM_IDL_INT16, GPIPM_IDL_UINT16,
  GPIPM_IDL_INT32, GPIPM_IDL_UINT32, GPIPM_IDL_INT64, GPIPM_IDL_UINT64, GPIPM_IDL_FLOAT32, GPIPM_IDL_FLOAT64,
  GPIPM_IDL_STRING, GPIPM_IDL_WSTRING, GPIPM_IDL_STRUCT
};
enum gpipm_idl_container { GPIPM_IDL_SINGLE, GPIPM_IDL_ARRAY, GPIPM_IDL_SEQUENCE };

typedef struct gpipm_idl_type {
  int kind;                  /* enum gpipm_idl_kind */
  const char* struct_scope;  /* STRUCT: the modules, "sensor_msgs::msg" or "sensor_msgs::msg::dds_" */
  const char* struct_name;   /* STRUCT: its identifier */
  uint32_t string_bound;     /* (W)STRING: 0 unbounded */
} gpipm_idl_type_t;

typedef struct gpipm_idl_callbacks {
  void* context;
  /* `where` is file:line:column. Each returns 0 to go on, non-zero to stop the walk. */
  int (*on_struct)(void* context, const char* where, const char* file, const char* scope, const char* name);
  int (*on_field)(void* context, const char* where, const char* name, const gpipm_idl_type_t* type, int container,
                  uint32_t size, const char* default_literal /* or NULL */);
  int (*on_constant)(void* context, const char* where, const char* scope, const char* constants_module,
                     const char* name, const gpipm_idl_type_t* type, const char* literal);
  /* Something the model cannot express; the walk stops after it. */
  void (*on_error)(void* context, const char* where, const char* message);
} gpipm_idl_callbacks_t;

/* Returns 0 when every declaration was reported, non-zero when a callback stopped the walk or on_error was called. */
int gpipm_idl_walk(const struct idl_pstate* pstate, const gpipm_idl_callbacks_t* callbacks);

/* Parses a self-contained IDL text (no preprocessor), case-sensitive, and walks it. Returns -1 when it does not
   parse (libidl prints why), else what gpipm_idl_walk returns. */
int gpipm_idl_walk_text(const char* text, const gpipm_idl_callbacks_t* callbacks);

#ifdef __cplusplus
}
#endif

#endif
