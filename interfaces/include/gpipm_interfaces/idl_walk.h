/* The IDL front end's walk over libidl's tree, in C: libidl's headers are not valid C++. It reports each struct,
   member, enum and constant through callbacks, with types resolved (typedefs followed, forward declarations to
   their definitions, struct and enum references as scoped names). It refuses only what no consumer can model
   (unions, bitmasks, maps, long double, fixed, any, arrays of size 0); the consumers refuse what they cannot use:
   idl_model.cpp (the code generator) everything without a ROS 2 form, gpipm_bag's schema model very little. */
#ifndef GPIPM_INTERFACES_IDL_WALK_H
#define GPIPM_INTERFACES_IDL_WALK_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

struct idl_pstate;

/* Kinds; the first 16 as gpipm_interfaces::model::Primitive numbers them. */
enum gpipm_idl_kind {
  GPIPM_IDL_BOOL, GPIPM_IDL_OCTET, GPIPM_IDL_CHAR, GPIPM_IDL_INT8, GPIPM_IDL_UINT8, GPIPM_IDL_INT16, GPIPM_IDL_UINT16,
  GPIPM_IDL_INT32, GPIPM_IDL_UINT32, GPIPM_IDL_INT64, GPIPM_IDL_UINT64, GPIPM_IDL_FLOAT32, GPIPM_IDL_FLOAT64,
  GPIPM_IDL_STRING, GPIPM_IDL_WSTRING, GPIPM_IDL_STRUCT,
  GPIPM_IDL_ENUM, GPIPM_IDL_SEQUENCE, GPIPM_IDL_ARRAY
};
enum gpipm_idl_extensibility { GPIPM_IDL_FINAL, GPIPM_IDL_APPENDABLE, GPIPM_IDL_MUTABLE };

/* A type as a chain: `long grid[8][2]` is ARRAY(8) of ARRAY(2) of INT32, `sequence<string<4>, 5>` SEQUENCE(5) of
   STRING(4). An array typedef used in a declarator adds its dimensions inside the declarator's. */
typedef struct gpipm_idl_type gpipm_idl_type_t;
struct gpipm_idl_type {
  int kind;                          /* enum gpipm_idl_kind */
  const char* scope;                 /* STRUCT, ENUM: the modules around it, "sensor_msgs::msg" ("" if none) */
  const char* name;                  /* STRUCT, ENUM: its identifier */
  uint32_t bound;                    /* (W)STRING, SEQUENCE: 0 unbounded; ARRAY: the element count */
  const gpipm_idl_type_t* element;   /* SEQUENCE, ARRAY */
};

typedef struct gpipm_idl_where {
  const char* text;  /* "file:line:column" ("<idl>" for a parsed text) */
  uint32_t line, column;
} gpipm_idl_where_t;

typedef struct gpipm_idl_struct_info {
  const char* base_scope;  /* the struct it inherits from, or NULL */
  const char* base_name;
  int extensibility;       /* enum gpipm_idl_extensibility */
  int has_keylist;         /* #pragma keylist */
} gpipm_idl_struct_info_t;

typedef struct gpipm_idl_member_info {
  int key, optional;              /* @key, @optional */
  const char* default_literal;    /* @default, as C++ accepts it, or NULL */
} gpipm_idl_member_info_t;

typedef struct gpipm_idl_callbacks {
  void* context;
  /* Each returns 0 to go on, non-zero to stop the walk. Members follow their struct, enumerators their enum. */
  int (*on_struct)(void* context, const gpipm_idl_where_t* where, const char* file, const char* scope,
                   const char* name, const gpipm_idl_struct_info_t* info);
  int (*on_member)(void* context, const gpipm_idl_where_t* where, const char* name, const gpipm_idl_type_t* type,
                   const gpipm_idl_member_info_t* info);
  int (*on_enum)(void* context, const gpipm_idl_where_t* where, const char* scope, const char* name,
                 uint32_t bit_bound);
  int (*on_enumerator)(void* context, const gpipm_idl_where_t* where, const char* name, uint32_t value);
  int (*on_constant)(void* context, const gpipm_idl_where_t* where, const char* scope, const char* constants_module,
                     const char* name, const gpipm_idl_type_t* type, const char* literal);
  /* Something libidl or the walk refused; the walk stops after it. */
  void (*on_error)(void* context, const gpipm_idl_where_t* where, const char* message);
} gpipm_idl_callbacks_t;

/* Returns 0 when every declaration was reported, non-zero when a callback stopped the walk or on_error was called. */
int gpipm_idl_walk(const struct idl_pstate* pstate, const gpipm_idl_callbacks_t* callbacks);

/* Parses a self-contained IDL text, case-sensitive, with annotations and IDL 4 types, and walks it. Preprocessor
   lines (#include guards, #include of what the text already holds) are blanked, keeping the line numbers.
   Unannotated structs are final. A text libidl rejects is reported through on_error with libidl's message and
   place. Returns 0 as gpipm_idl_walk does, non-zero otherwise. */
int gpipm_idl_walk_text(const char* text, const gpipm_idl_callbacks_t* callbacks);

#ifdef __cplusplus
}
#endif

#endif
