/* The upwash generator plugin for Cyclone's IDL compiler: `idlc -l
   PATH/libcycloneddsidlupwash.so -o DIR idl/upwash.idl` writes, from the one
   parse, the project's message structs, finite() checks and field visitor
   (DIR/upwash/dds/) and both vendors' converters (DIR/fastdds_convert.cpp,
   DIR/cyclonedds_convert.cpp).
   idlc finds the entry point by its name, `generate` (idlc/generator.h).

   The parse tree -> builder calls (builder.h). Walks the module tree
   directly (a module's definitions are a list linked by idl_next) and refuses,
   with FILE:LINE, every construct the emitters do not map: unions, sequences,
   unbounded strings, @optional, non-@final or derived structs, nested structs,
   multi-dimensional arrays, array typedefs, constants other than `const long`. */
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

#include "idl/processor.h"
#include "idl/tree.h"
#include "idlc/generator.h"

#include "builder.h"

enum { max_depth = 16 };

typedef struct reader {
  upwash_builder* b;
  const char* scope[max_depth]; /* the modules around the node being read */
  size_t depth;
  const char* message_module[max_depth]; /* the module of the first type */
  size_t message_depth;                  /* 0 until the first type */
  char* error;
  size_t error_size;
  jmp_buf fail;
} reader;

/* Writes "FILE:LINE: what" into the error and unwinds to upwash_read_tree. */
_Noreturn static void fail(reader* r, const void* node, const char* what) {
  const idl_location_t* where = idl_location(node);
  const char* file = where != NULL && where->first.file != NULL ? where->first.file->name : "?";
  const unsigned line = where != NULL ? (unsigned)where->first.line : 0u;
  snprintf(r->error, r->error_size, "%s:%u: %s", file, line, what);
  longjmp(r->fail, 1);
}

/* Types live in one module (the first that declares one); the C++ namespace stands for it. */
static void in_message_module(reader* r, const void* node) {
  if (r->message_depth == 0) {
    if (r->depth == 0) fail(r, node, "types must be declared in a module");
    for (size_t i = 0; i < r->depth; ++i) {
      r->message_module[i] = r->scope[i];
      upwash_builder_module(r->b, r->scope[i]);
    }
    r->message_depth = r->depth;
  }
  int same = r->depth == r->message_depth;
  for (size_t i = 0; same && i < r->depth; ++i) same = strcmp(r->scope[i], r->message_module[i]) == 0;
  if (!same) fail(r, node, "every type must be declared in the module of the first one");
}

static void read_const(reader* r, const idl_const_t* node) {
  int inside = r->message_depth != 0 && r->depth >= r->message_depth;
  for (size_t i = 0; inside && i < r->message_depth; ++i) inside = strcmp(r->scope[i], r->message_module[i]) == 0;
  if (!inside) fail(r, node, "a constant must follow the first type, in its module or a module inside it");
  if (idl_type(node->type_spec) != IDL_LONG || !idl_is_literal(node->const_expr)) {
    fail(r, node, "only `const long` constants are mapped");
  }
  char scope[256] = "";
  for (size_t i = r->message_depth; i < r->depth; ++i) {
    if (i > r->message_depth) strncat(scope, "::", sizeof scope - strlen(scope) - 1);
    strncat(scope, r->scope[i], sizeof scope - strlen(scope) - 1);
  }
  const idl_literal_t* literal = node->const_expr;
  upwash_builder_constant(r->b, scope, node->name->identifier, literal->value.int32);
}

static void read_typedef(reader* r, const idl_typedef_t* node) {
  in_message_module(r, node);
  const idl_declarator_t* d;
  IDL_FOREACH(d, node->declarators) {
    if (!idl_is_bounded_string(node->type_spec) || idl_is_array(d)) {
      fail(r, d, "only `typedef string<N> Name;` is mapped");
    }
    upwash_builder_bound(r->b, idl_identifier(d), idl_bound(node->type_spec));
  }
}

static void read_enum(reader* r, const idl_enum_t* node) {
  in_message_module(r, node);
  upwash_builder_enum(r->b, node->name->identifier);
  const idl_enumerator_t* e;
  IDL_FOREACH(e, node->enumerators) { upwash_builder_enumerator(r->b, e->name->identifier, e->value.value); }
}

static void read_field(reader* r, const idl_member_t* member, const idl_declarator_t* declarator) {
  uint32_t array_size = 0;
  if (idl_is_array(declarator)) {
    if (idl_degree(declarator->const_expr) != 1) fail(r, declarator, "only one-dimensional arrays are mapped");
    array_size = idl_array_size(declarator);
  }
  const void* type = idl_strip(member->type_spec, IDL_STRIP_ALIASES);
  if (idl_is_array(type)) fail(r, member, "array typedefs are not mapped");
  upwash_field_kind kind;
  const char* enum_name = NULL;
  uint32_t bound = 0;
  switch (idl_type(type)) {
    case IDL_STRING:
      if (!idl_is_bounded_string(type)) fail(r, member, "strings must be bounded (string<N>)");
      kind = UPWASH_FIELD_BOUNDED_STRING;
      bound = idl_bound(type);
      break;
    case IDL_ENUM:
      kind = UPWASH_FIELD_ENUM;
      enum_name = idl_identifier(type);
      break;
    case IDL_DOUBLE:
      kind = UPWASH_FIELD_DOUBLE;
      break;
    case IDL_LONG:
      kind = UPWASH_FIELD_INT32;
      break;
    case IDL_ULLONG:
      kind = UPWASH_FIELD_UINT64;
      break;
    default:
      fail(r, member, "only bounded strings, enums, double, long and unsigned long long are mapped");
  }
  if (array_size != 0 && kind != UPWASH_FIELD_DOUBLE) fail(r, member, "only arrays of double are mapped");
  upwash_builder_field(r->b, declarator->name->identifier, kind, enum_name, bound, array_size, member->key.value);
}

static void read_struct(reader* r, const idl_struct_t* node) {
  in_message_module(r, node);
  if (node->inherit_spec != NULL) fail(r, node, "struct inheritance is not mapped");
  if (node->extensibility.value != IDL_FINAL) fail(r, node, "every struct must be @final (XCDR1 for Fast DDS 2.9)");
  upwash_builder_message(r->b, node->name->identifier);
  const idl_member_t* member;
  IDL_FOREACH(member, node->members) {
    if (member->optional.value) fail(r, member, "@optional is not mapped");
    const idl_declarator_t* d;
    IDL_FOREACH(d, member->declarators) { read_field(r, member, d); }
  }
}

static void read_definitions(reader* r, const void* list) {
  const void* node;
  IDL_FOREACH(node, list) {
    if (idl_is_module(node)) {
      const idl_module_t* module = node;
      if (r->depth == max_depth) fail(r, node, "modules nested too deep");
      r->scope[r->depth++] = module->name->identifier;
      read_definitions(r, module->definitions);
      --r->depth;
    } else if (idl_is_const(node)) {
      read_const(r, node);
    } else if (idl_is_typedef(node)) {
      read_typedef(r, node);
    } else if (idl_is_enum(node)) {
      read_enum(r, node);
    } else if (idl_is_struct(node)) {
      read_struct(r, node);
    } else {
      char what[128];
      snprintf(what, sizeof what, "the upwash generator does not map a %s", idl_construct(node));
      fail(r, node, what);
    }
  }
}

/* Walks the parsed file into b; 0 on success, else -1 with "FILE:LINE: REASON" in error. */
static int read_tree(const idl_pstate_t* pstate, upwash_builder* b, char* error, size_t error_size) {
  reader r;
  memset(&r, 0, sizeof r);
  r.b = b;
  r.error = error;
  r.error_size = error_size;
  if (setjmp(r.fail) != 0) return -1;
  read_definitions(&r, pstate->root);
  if (r.message_depth == 0) {
    snprintf(error, error_size, "the IDL declares no type");
    return -1;
  }
  return 0;
}

/* idlc's entry point: 0 on success, else -1 with the reason on stderr. */
__attribute__((visibility("default"))) int generate(const idl_pstate_t* pstate, const idlc_generator_config_t* config) {
  char error[512] = "";
  upwash_builder* b = upwash_builder_new();
  if (b == NULL) {
    fprintf(stderr, "upwash idlc plugin: out of memory\n");
    return -1;
  }
  const char* idl_name = pstate->sources != NULL ? pstate->sources->file->name : "the IDL";
  const char* output_dir = config->output_dir != NULL ? config->output_dir : ".";
  int result = read_tree(pstate, b, error, sizeof error);
  if (result == 0) result = upwash_builder_write(b, output_dir, idl_name, error, sizeof error);
  upwash_builder_delete(b);
  if (result != 0) fprintf(stderr, "upwash idlc plugin: %s\n", error);
  return result;
}
