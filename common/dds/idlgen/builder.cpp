// The C++ side of builder.h: the reader's calls fill a Schema, which is then
// written out through the emitters.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <string>

#include "builder.h"
#include "schema.hpp"

struct upwash_builder {
  upwash::idlgen::Schema schema;
};

namespace {

std::vector<std::string> split_scope(const std::string& scope) {
  std::vector<std::string> parts;
  for (std::size_t start = 0; start < scope.size();) {
    const std::size_t end = scope.find("::", start);
    parts.push_back(scope.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 2;
  }
  return parts;
}

/// Writes text to path unless the file holds it already (so that an IDL change
/// that leaves a generated file as it was, e.g. a comment, rebuilds nothing).
void write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  if (std::ifstream in(path, std::ios::binary); in) {
    const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (old == text) return;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

upwash::idlgen::FieldKind field_kind(upwash_field_kind kind) {
  using upwash::idlgen::FieldKind;
  switch (kind) {
    case UPWASH_FIELD_BOUNDED_STRING:
      return FieldKind::bounded_string;
    case UPWASH_FIELD_ENUM:
      return FieldKind::enumeration;
    case UPWASH_FIELD_DOUBLE:
      return FieldKind::float64;
    case UPWASH_FIELD_INT32:
      return FieldKind::int32;
    case UPWASH_FIELD_UINT64:
      return FieldKind::uint64;
  }
  throw upwash::idlgen::SchemaError("unknown field kind");
}

}  // namespace

extern "C" {

void upwash_builder_module(upwash_builder* b, const char* part) { b->schema.module.emplace_back(part); }

void upwash_builder_bound(upwash_builder* b, const char* name, uint32_t bound) {
  b->schema.bounds.push_back({.name = name, .bound = bound});
}

void upwash_builder_enum(upwash_builder* b, const char* name) {
  b->schema.enums.push_back({.name = name, .enumerators = {}, .values = {}});
}

void upwash_builder_enumerator(upwash_builder* b, const char* name, uint32_t value) {
  b->schema.enums.back().enumerators.emplace_back(name);
  b->schema.enums.back().values.push_back(value);
}

void upwash_builder_constant(upwash_builder* b, const char* scope, const char* name, int32_t value) {
  b->schema.constants.push_back({.scope = split_scope(scope), .name = name, .value = value});
}

void upwash_builder_message(upwash_builder* b, const char* name) {
  b->schema.messages.push_back({.name = name, .fields = {}});
}

void upwash_builder_field(upwash_builder* b, const char* name, upwash_field_kind kind, const char* enum_name,
                          uint32_t bound, uint32_t array_size, bool key) {
  b->schema.messages.back().fields.push_back({.name = name,
                                              .kind = field_kind(kind),
                                              .enum_name = enum_name != nullptr ? enum_name : "",
                                              .bound = bound,
                                              .array_size = array_size,
                                              .key = key});
}

upwash_builder* upwash_builder_new(void) { return new (std::nothrow) upwash_builder; }

void upwash_builder_delete(upwash_builder* b) { delete b; }

int upwash_builder_write(const upwash_builder* b, const char* output_dir, const char* idl_name, char* error,
                         size_t error_size) {
  using namespace upwash::idlgen;
  try {
    const Schema& schema = b->schema;
    const std::filesystem::path dir = output_dir;
    write(dir / "upwash/dds/messages.hpp", emit_messages(schema, idl_name));
    write(dir / "upwash/dds/finite.hpp", emit_finite(schema, idl_name));
    write(dir / "upwash/dds/fields.hpp", emit_fields(schema, idl_name));
    write(dir / "fastdds_convert.cpp", emit_fastdds_convert(schema, idl_name));
    write(dir / "cyclonedds_convert.cpp", emit_cyclonedds_convert(schema, idl_name));
    return 0;
  } catch (const std::exception& e) {
    std::snprintf(error, error_size, "%s", e.what());
    return -1;
  }
}

}  // extern "C"
