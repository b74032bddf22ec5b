// Strict number parsing, the one place text becomes a number: the whole text must be the number
// (no empty text, no leading blanks, no trailing characters), and it must be finite.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace upwash::params {

/// The finite number `text` spells, all of it ("1.5", "+2", "-3e-4"; not "1.5abc", "", " 1", "inf").
/// Throws std::invalid_argument: "expected a number, got 'TEXT'" or "must be finite, got 'TEXT'".
double parse_double(std::string_view text);

/// The int `text` spells in decimal digits with an optional sign ("11", "-3"; not "2.0", "1e3").
/// Throws std::invalid_argument: "expected an integer, got 'TEXT'".
int parse_int(std::string_view text);

/// The whole number >= 0 `text` spells in decimal digits only ("42"; not "-1", "+1", "4.0").
/// Throws std::invalid_argument: "expected a whole number >= 0, got 'TEXT'".
std::uint64_t parse_uint(std::string_view text);

/// The shortest text that parse_double reads back as exactly `value`.
std::string format_double(double value);

}  // namespace upwash::params
