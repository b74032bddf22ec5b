// Schema -> C++ text: the project's message structs, the finite-value checks,
// a field visitor for tests, and both vendors' converters.
//
// The naming rule (IDL name -> C++ name) is written down in idl/upwash.idl's
// header comment; enumerator_name() and the namespace below implement it.
#include <cctype>
#include <functional>
#include <string>
#include <vector>

#include "schema.hpp"

namespace upwash::idlgen {
namespace {

constexpr const char* kNamespace = "upwash::dds";

std::string header(const std::string& idl_name, const std::string& what) {
  return "// " + what + "\n//\n// Generated from " + idl_name +
         " by the upwash idlc plugin (common/dds/idlgen) at build time; do not edit.\n"
         "// The IDL is the documentation of every type, field, unit and constant.\n";
}

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string out;
  for (const std::string& part : parts) {
    if (!out.empty()) out += separator;
    out += part;
  }
  return out;
}

/// ROLE_LEADER -> leader.
std::string enumerator_name(const std::string& idl) {
  const std::size_t underscore = idl.find('_');
  std::string out = underscore == std::string::npos ? idl : idl.substr(underscore + 1);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

const Enum& find_enum(const Schema& schema, const std::string& name) {
  for (const Enum& e : schema.enums) {
    if (e.name == name) return e;
  }
  throw SchemaError("enum " + name + " is used before it is declared");
}

std::string cpp_type(const Field& f) {
  std::string scalar;
  switch (f.kind) {
    case FieldKind::bounded_string:
      scalar = "std::string";
      break;
    case FieldKind::enumeration:
      scalar = f.enum_name;
      break;
    case FieldKind::float64:
      scalar = "double";
      break;
    case FieldKind::int32:
      scalar = "std::int32_t";
      break;
    case FieldKind::uint64:
      scalar = "std::uint64_t";
      break;
  }
  if (f.array_size == 0) return scalar;
  return "std::array<" + scalar + ", " + std::to_string(f.array_size) + ">";
}

std::string cpp_initializer(const Schema& schema, const Field& f) {
  if (f.array_size != 0) return "{}";
  switch (f.kind) {
    case FieldKind::bounded_string:
      return "";
    case FieldKind::enumeration: {
      const Enum& e = find_enum(schema, f.enum_name);
      return " = " + e.name + "::" + enumerator_name(e.enumerators.front());
    }
    case FieldKind::float64:
      return " = 0.0";
    case FieldKind::int32:
    case FieldKind::uint64:
      return " = 0";
  }
  return "";
}

/// Fully qualified name of an IDL type as fastddsgen's C++ names it.
std::string fastdds_name(const Schema& schema, const std::string& name) {
  return "::" + join(schema.module, "::") + "::" + name;
}

/// Name of an IDL type as idlc's C names it.
std::string cyclonedds_name(const Schema& schema, const std::string& name) {
  return join(schema.module, "_") + "_" + name;
}

std::string quoted_field(const Message& m, const Field& f) { return "\"" + m.name + "." + f.name + "\""; }

}  // namespace

std::string emit_messages(const Schema& schema, const std::string& idl_name) {
  std::string out = header(idl_name, "upwash's wire messages as plain C++ structs (no vendor types).");
  out += "#pragma once\n\n#include <array>\n#include <cstddef>\n#include <cstdint>\n#include <string>\n\n";
  out += "namespace " + std::string(kNamespace) + " {\n\n";
  for (const StringBound& b : schema.bounds) {
    out += "/// Longest " + b.name + " the wire carries (IDL `string<" + std::to_string(b.bound) + ">`).\n";
    out += "inline constexpr std::size_t kMax" + b.name + "Length = " + std::to_string(b.bound) + ";\n";
  }
  for (const Enum& e : schema.enums) {
    out += "\nenum class " + e.name + " : std::int32_t {\n";
    for (std::size_t i = 0; i < e.enumerators.size(); ++i) {
      out += "  " + enumerator_name(e.enumerators[i]) + " = " + std::to_string(e.values[i]) + ",\n";
    }
    out += "};\n";
  }
  std::vector<std::string> open;  // the namespaces of the previous constant
  auto reopen = [&](const std::vector<std::string>& scope) {
    if (scope == open) return;
    if (!open.empty()) out += "}  // namespace " + join(open, "::") + "\n";
    if (!scope.empty()) out += "\nnamespace " + join(scope, "::") + " {\n";
    open = scope;
  };
  for (const Constant& c : schema.constants) {
    reopen(c.scope);
    if (c.scope.empty()) out += "\n";
    out += "inline constexpr std::int32_t " + c.name + " = " + std::to_string(c.value) + ";\n";
  }
  reopen({});
  for (const Message& m : schema.messages) {
    out += "\nstruct " + m.name + " {\n";
    for (const Field& f : m.fields) {
      out += "  " + cpp_type(f) + " " + f.name + cpp_initializer(schema, f) + ";";
      if (f.key) out += "  ///< @key";
      out += "\n";
    }
    out += "  bool operator==(const " + m.name + "&) const = default;\n};\n";
  }
  out +=
      "\n/// Every message type, X(Msg): the topic table and the vendor backends\n"
      "/// (explicit instantiations, wire traits) are written once over it.\n"
      "#define UPWASH_DDS_FOR_EACH_MESSAGE(X)";
  for (const Message& m : schema.messages) out += " \\\n  X(" + m.name + ")";
  out += "\n\n}  // namespace " + std::string(kNamespace) + "\n";
  return out;
}

std::string emit_finite(const Schema& schema, const std::string& idl_name) {
  std::string out = header(idl_name, "Is a message's every number finite? (docs/PROTOCOL.md, \"Invalid data\")");
  out += "#pragma once\n\n#include <algorithm>\n#include <cmath>\n\n#include \"upwash/dds/messages.hpp\"\n\n";
  out += "namespace " + std::string(kNamespace) + " {\n";
  for (const Message& m : schema.messages) {
    std::vector<std::string> terms;
    for (const Field& f : m.fields) {
      if (f.kind != FieldKind::float64) continue;
      if (f.array_size == 0) {
        terms.push_back("std::isfinite(m." + f.name + ")");
      } else {
        terms.push_back("std::ranges::all_of(m." + f.name + ", [](double v) { return std::isfinite(v); })");
      }
    }
    out += "\n/// True when every double (and every array element) of the " + m.name + " is finite.\n";
    if (terms.empty()) {
      out += "inline bool finite(const " + m.name + "& /*m*/) noexcept { return true; }\n";
    } else {
      out += "inline bool finite(const " + m.name + "& m) noexcept {\n  return " + join(terms, " &&\n         ") +
             ";\n}\n";
    }
  }
  out += "\n}  // namespace " + std::string(kNamespace) + "\n";
  return out;
}

std::string emit_fields(const Schema& schema, const std::string& idl_name) {
  std::string out = header(idl_name, "Every field of every message, visited in declaration order (for tests).");
  out +=
      "#pragma once\n\n#include <concepts>\n#include <cstddef>\n#include <string_view>\n#include <type_traits>\n\n"
      "#include \"upwash/dds/messages.hpp\"\n\n";
  out += "namespace " + std::string(kNamespace) + " {\n\n";
  out +=
      "/// A field as visit_fields() hands it over.\nstruct FieldInfo {\n"
      "  std::string_view name;      ///< the IDL member name\n"
      "  std::size_t max_length = 0;  ///< a bounded string's bound; 0 for other fields\n};\n";
  for (const Message& m : schema.messages) {
    out += "\n/// Calls f(FieldInfo, field) for every field of a (const) " + m.name + ".\n";
    out += "template <class M, class F>\n  requires std::same_as<std::remove_const_t<M>, " + m.name +
           ">\nvoid visit_fields(M& m, F&& f) {\n";
    for (const Field& f : m.fields) {
      out += "  f(FieldInfo{\"" + f.name + "\", " + std::to_string(f.bound) + "}, m." + f.name + ");\n";
    }
    out += "}\n";
  }
  out += "\n}  // namespace " + std::string(kNamespace) + "\n";
  return out;
}

namespace {

/// One vendor's spelling of the conversions, field by field.
struct Spelling {
  std::string what;                                                       ///< the file's first comment line
  std::function<std::string(const std::string&)> wire_name;               ///< IDL type name -> vendor type
  std::function<std::string(const Message&, const Field&)> to_statement;  ///< `to.x = from.x;` in to_wire
  std::function<std::string(const Field&)> from_expression;               ///< the value of `.x` in from_wire
};

/// to_wire(const Msg&, Wire&) and `Msg from_wire(const Wire&)` for every message, spelled for one vendor.
std::string emit_converters(const Schema& schema, const std::string& idl_name, const Spelling& spelling) {
  std::string out = header(idl_name, spelling.what);
  out += "#include \"wire.hpp\"\n\nnamespace upwash::dds::detail {\n";
  for (const Message& m : schema.messages) {
    const std::string wire = spelling.wire_name(m.name);
    out += "\nvoid to_wire(const " + m.name + "& from, " + wire + "& to) {\n";
    for (const Field& f : m.fields) out += "  " + spelling.to_statement(m, f) + "\n";
    out += "}\n\n" + m.name + " from_wire(const " + wire + "& from) {\n  return {";
    std::vector<std::string> inits;
    for (const Field& f : m.fields) inits.push_back("." + f.name + " = " + spelling.from_expression(f));
    out += join(inits, ",\n          ") + "};\n}\n";
  }
  out += "\n}  // namespace upwash::dds::detail\n";
  return out;
}

}  // namespace

std::string emit_fastdds_convert(const Schema& schema, const std::string& idl_name) {
  const auto wire_name = [&](const std::string& name) { return fastdds_name(schema, name); };
  return emit_converters(
      schema, idl_name,
      {.what = "Fast DDS backend: project structs <-> fastddsgen classes, one pair per message.",
       .wire_name = wire_name,
       .to_statement = [&](const Message& m, const Field& f) -> std::string {
         switch (f.kind) {
           case FieldKind::bounded_string:
             return "set_bounded(to." + f.name + "(), from." + f.name + ", " + quoted_field(m, f) + ");";
           case FieldKind::enumeration:
             return "to." + f.name + "(static_cast<" + wire_name(f.enum_name) + ">(from." + f.name + "));";
           default:
             return "to." + f.name + "(from." + f.name + ");";
         }
       },
       .from_expression = [](const Field& f) -> std::string {
         switch (f.kind) {
           case FieldKind::bounded_string:
             return "from." + f.name + "().to_string()";
           case FieldKind::enumeration:
             return "static_cast<" + f.enum_name + ">(from." + f.name + "())";
           default:
             return "from." + f.name + "()";
         }
       }});
}

std::string emit_cyclonedds_convert(const Schema& schema, const std::string& idl_name) {
  const auto wire_name = [&](const std::string& name) { return cyclonedds_name(schema, name); };
  return emit_converters(schema, idl_name,
                         {.what = "Cyclone DDS backend: project structs <-> idlc structs, one pair per message.",
                          .wire_name = wire_name,
                          .to_statement = [&](const Message& m, const Field& f) -> std::string {
                            if (f.kind == FieldKind::bounded_string) {
                              return "set_bounded(to." + f.name + ", from." + f.name + ", " + quoted_field(m, f) + ");";
                            }
                            if (f.array_size != 0) return "set_array(to." + f.name + ", from." + f.name + ");";
                            if (f.kind == FieldKind::enumeration) {
                              return "to." + f.name + " = static_cast<" + wire_name(f.enum_name) + ">(from." + f.name +
                                     ");";
                            }
                            return "to." + f.name + " = from." + f.name + ";";
                          },
                          .from_expression = [](const Field& f) -> std::string {
                            if (f.kind == FieldKind::bounded_string) return "get_bounded(from." + f.name + ")";
                            if (f.array_size != 0) return "get_array(from." + f.name + ")";
                            if (f.kind == FieldKind::enumeration)
                              return "static_cast<" + f.enum_name + ">(from." + f.name + ")";
                            return "from." + f.name;
                          }});
}

}  // namespace upwash::idlgen
