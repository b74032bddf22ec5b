#include "upwash/params/numbers.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using namespace upwash::params;

namespace {

/// The reason `parse` refuses `text` with ("" if accepted).
template <class Parse>
std::string refusal(Parse parse, const std::string& text) {
  try {
    parse(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParseDouble, ReadsWholeNumbers) {
  EXPECT_EQ(parse_double("1.5"), 1.5);
  EXPECT_EQ(parse_double("-3e-4"), -3e-4);
  EXPECT_EQ(parse_double("+2"), 2.0);
  EXPECT_EQ(parse_double("0"), 0.0);
}

TEST(ParseDouble, RefusesTrailingCharactersEmptyTextAndBlanks) {
  const auto parse = [](const std::string& t) { return parse_double(t); };
  EXPECT_EQ(refusal(parse, "1.5abc"), "expected a number, got '1.5abc'");
  EXPECT_EQ(refusal(parse, ""), "expected a number, got ''");
  EXPECT_EQ(refusal(parse, " 1"), "expected a number, got ' 1'");
  EXPECT_EQ(refusal(parse, "1 "), "expected a number, got '1 '");
  EXPECT_EQ(refusal(parse, "+-1"), "expected a number, got '+-1'");
  EXPECT_EQ(refusal(parse, "1,5"), "expected a number, got '1,5'");
}

TEST(ParseDouble, RefusesNonFiniteIncludingYamlSpellings) {
  const auto parse = [](const std::string& t) { return parse_double(t); };
  for (const std::string t : {"inf", "-inf", "nan", "NaN", ".inf", "-.inf", ".nan"})
    EXPECT_EQ(refusal(parse, t), "must be finite, got '" + t + "'") << t;
}

TEST(ParseInt, RefusesFractionsExponentsAndOverflow) {
  EXPECT_EQ(parse_int("11"), 11);
  EXPECT_EQ(parse_int("-3"), -3);
  const auto parse = [](const std::string& t) { return parse_int(t); };
  for (const std::string t : {"2.0", "1e3", "", "7x", "99999999999"})
    EXPECT_EQ(refusal(parse, t), "expected an integer, got '" + t + "'") << t;
}

TEST(ParseUint, DigitsOnly) {
  EXPECT_EQ(parse_uint("18446744073709551615"), 18446744073709551615ull);
  const auto parse = [](const std::string& t) { return parse_uint(t); };
  for (const std::string t : {"-1", "+1", "4.0", "", "12abc"})
    EXPECT_EQ(refusal(parse, t), "expected a whole number >= 0, got '" + t + "'") << t;
}

TEST(FormatDouble, ReadsBackExactly) {
  for (const double v : {0.1, 1.0 / 3.0, 1e-17, 9.144 * 0.003, -2.5e300, 0.07853981633974483})
    EXPECT_EQ(parse_double(format_double(v)), v) << format_double(v);
  EXPECT_EQ(format_double(0.001), "0.001");
}
