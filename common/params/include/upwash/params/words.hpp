// Enum word tables: each enum's words written once, used to parse, to write and to list the
// valid values in help and in error messages.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace upwash::params {

/// One enum value and the word that names it in files and on the command line.
template <class Enum>
struct Word {
  std::string_view word;
  Enum value;
};

/// The words of a table joined by `separator`: "a, b, c" or "a|b|c".
template <class Words>
std::string word_list(const Words& words, std::string_view separator = ", ") {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : std::string(separator)) + std::string(w.word);
  return out;
}

/// `items` joined by `separator`.
inline std::string join(const std::vector<std::string>& items, std::string_view separator = ", ") {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : std::string(separator)) + item;
  return out;
}

/// The value `text` names. Throws std::invalid_argument "unknown value 'TEXT' (valid: a, b)".
template <class Words>
auto parse_word(const Words& words, std::string_view text) {
  for (const auto& w : words)
    if (w.word == text) return w.value;
  throw std::invalid_argument("unknown value '" + std::string(text) + "' (valid: " + word_list(words) + ")");
}

/// The word naming `value`. Throws std::logic_error if the table lacks it.
template <class Words, class Enum>
std::string_view word_of(const Words& words, Enum value) {
  for (const auto& w : words)
    if (w.value == value) return w.word;
  throw std::logic_error("enum value " + std::to_string(static_cast<int>(value)) + " has no word");
}

}  // namespace upwash::params
