#include "upwash/params/numbers.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace upwash::params {
namespace {

/// Parses all of `text` with std::from_chars; false on an empty text, an error or a trailing rest.
template <class Number>
bool parse_all(std::string_view text, Number& out) {
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc() && end == text.data() + text.size();
}

/// from_chars takes no leading '+': drop one that starts a number.
std::string_view without_plus(std::string_view text) {
  return text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+' ? text.substr(1) : text;
}

/// YAML's spellings of infinity and NaN (.inf, -.inf, .NaN, ...), which from_chars does not read.
bool yaml_non_finite(std::string_view text) {
  std::string t;
  for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return t == ".inf" || t == "+.inf" || t == "-.inf" || t == ".nan";
}

}  // namespace

double parse_double(std::string_view text) {
  double value = 0.0;
  if (!parse_all(without_plus(text), value)) {
    if (yaml_non_finite(text)) throw std::invalid_argument("must be finite, got '" + std::string(text) + "'");
    throw std::invalid_argument("expected a number, got '" + std::string(text) + "'");
  }
  if (!std::isfinite(value)) throw std::invalid_argument("must be finite, got '" + std::string(text) + "'");
  return value;
}

int parse_int(std::string_view text) {
  int value = 0;
  if (!parse_all(without_plus(text), value))
    throw std::invalid_argument("expected an integer, got '" + std::string(text) + "'");
  return value;
}

std::uint64_t parse_uint(std::string_view text) {
  std::uint64_t value = 0;
  if (!parse_all(text, value))
    throw std::invalid_argument("expected a whole number >= 0, got '" + std::string(text) + "'");
  return value;
}

std::string format_double(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace upwash::params
