/* The interface between the plugin's C side (plugin.c: idlc's entry point and
   the tree reader; C because Cyclone's idl/ headers are C only) and its C++
   side (builder.cpp: the Schema; emit.cpp: the generated text). The reader
   hands every construct it maps over through these calls, in declaration
   order, then asks for the files to be written. */
#ifndef UPWASH_IDLGEN_BUILDER_H
#define UPWASH_IDLGEN_BUILDER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#if defined(__cplusplus)
extern "C" {
#endif

/** A Schema being filled (upwash::idlgen::Schema). */
typedef struct upwash_builder upwash_builder;

/** What a struct field holds. */
typedef enum upwash_field_kind {
  UPWASH_FIELD_BOUNDED_STRING,
  UPWASH_FIELD_ENUM,
  UPWASH_FIELD_DOUBLE,
  UPWASH_FIELD_INT32,
  UPWASH_FIELD_UINT64
} upwash_field_kind;

/** Appends one part of the message module's name (e.g. "upwash", then "msg"). */
void upwash_builder_module(upwash_builder* b, const char* part);
/** A `typedef string<bound> name;`. */
void upwash_builder_bound(upwash_builder* b, const char* name, uint32_t bound);
/** Starts an enum; its enumerators follow. */
void upwash_builder_enum(upwash_builder* b, const char* name);
void upwash_builder_enumerator(upwash_builder* b, const char* name, uint32_t value);
/** A `const long` in the module `scope` below the message module ("" or e.g. "drag_status"). */
void upwash_builder_constant(upwash_builder* b, const char* scope, const char* name, int32_t value);
/** Starts a struct; its fields follow. */
void upwash_builder_message(upwash_builder* b, const char* name);
/** One field; enum_name for UPWASH_FIELD_ENUM, bound for strings, array_size 0 for a scalar. */
void upwash_builder_field(upwash_builder* b, const char* name, upwash_field_kind kind, const char* enum_name,
                          uint32_t bound, uint32_t array_size, bool key);

/** A new, empty Schema; NULL when out of memory. */
upwash_builder* upwash_builder_new(void);
void upwash_builder_delete(upwash_builder* b);
/** Writes every generated file under output_dir; 0 on success, else -1 with the reason in error. */
int upwash_builder_write(const upwash_builder* b, const char* output_dir, const char* idl_name, char* error,
                         size_t error_size);

#if defined(__cplusplus)
}
#endif

#endif /* UPWASH_IDLGEN_BUILDER_H */
