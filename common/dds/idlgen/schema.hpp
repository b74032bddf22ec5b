// The part of an IDL file the project's code generator understands, read from
// Cyclone's parse tree (read.c, through builder.h) into plain C++ so that the
// emitters (emit.cpp) never touch the parser's C types.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace upwash::idlgen {

/// A schema the emitters cannot map.
class SchemaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A `typedef string<N> Name;`: becomes kMaxNameLength = N.
struct StringBound {
  std::string name;
  std::uint32_t bound = 0;
};

/// A `const long name = value;` in a module below the message module.
struct Constant {
  std::vector<std::string> scope;  ///< modules below the message module, e.g. {"drag_status"}
  std::string name;
  std::int64_t value = 0;
};

/// An enum: IDL enumerator names and their (wire) values, in declaration order.
struct Enum {
  std::string name;
  std::vector<std::string> enumerators;
  std::vector<std::uint32_t> values;
};

/// What a field holds, in the terms the emitters need.
enum class FieldKind { bounded_string, enumeration, float64, int32, uint64 };

/// One member declarator of a struct.
struct Field {
  std::string name;
  FieldKind kind = FieldKind::float64;
  std::string enum_name;         ///< for FieldKind::enumeration
  std::uint32_t bound = 0;       ///< for FieldKind::bounded_string: the longest string
  std::uint32_t array_size = 0;  ///< 0 for a scalar, else the fixed array length
  bool key = false;
};

/// One struct: a message type, one topic.
struct Message {
  std::string name;
  std::vector<Field> fields;
};

/// Everything in the message module, in declaration order per kind.
struct Schema {
  std::vector<std::string> module;  ///< the IDL module holding the messages, e.g. {"upwash", "msg"}
  std::vector<StringBound> bounds;
  std::vector<Enum> enums;
  std::vector<Constant> constants;
  std::vector<Message> messages;
};

}  // namespace upwash::idlgen

namespace upwash::idlgen {

/// The project's message structs header (upwash/dds/messages.hpp).
std::string emit_messages(const Schema& schema, const std::string& idl_name);
/// The finite-value checks header (upwash/dds/finite.hpp).
std::string emit_finite(const Schema& schema, const std::string& idl_name);
/// The field visitor header (upwash/dds/fields.hpp), for tests that walk every field.
std::string emit_fields(const Schema& schema, const std::string& idl_name);
/// Fast DDS to_wire/from_wire over fastddsgen's classes.
std::string emit_fastdds_convert(const Schema& schema, const std::string& idl_name);
/// Cyclone DDS to_wire/from_wire over idlc's C structs.
std::string emit_cyclonedds_convert(const Schema& schema, const std::string& idl_name);

}  // namespace upwash::idlgen
