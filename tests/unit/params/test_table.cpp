#include "upwash/params/table.hpp"

#include <gtest/gtest.h>

#include <array>

using namespace upwash::params;

namespace {

enum class Colour { Red, Green };
constexpr std::array<Word<Colour>, 2> kColourWords{{{"red", Colour::Red}, {"green", Colour::Green}}};

struct Inner {
  double length_m = 1.0;
};
struct Settings {
  double gain = 2.0;
  int count = 3;
  Colour colour = Colour::Red;
  Eigen::Vector2d pair{1.0, 2.0};
  std::vector<double> list{5.0};
  Inner inner;
};

const Table<Inner>& inner_table() {
  static const Table<Inner> t({Rows<Inner>::length("length", &Inner::length_m, "a length")});
  return t;
}

const Table<Settings>& settings_table() {
  using R = Rows<Settings>;
  static const Table<Settings> t({
      R::number("gain", &Settings::gain, "-", Bound::Positive, "a gain"),
      R::integer("count", &Settings::count, 1, 10, "a count"),
      R::word("colour", &Settings::colour, kColourWords, "a colour"),
      R::vector("pair", &Settings::pair, Entries::PositiveNumbers, "-", "two numbers"),
      R::list("list", &Settings::list, Entries::Numbers, "-", "one or count numbers",
              [](const Settings& s, std::size_t n) {
                return n == 1 || n == static_cast<std::size_t>(s.count) ? "" : "expected 1 or count entries";
              }),
      R::section("inner", &Settings::inner, inner_table(), "nested"),
  });
  return t;
}

/// Reads `assignments` into default Settings; the refusal text, or "" when accepted.
std::string refusal(const std::vector<std::string>& assignments, Settings* out = nullptr) {
  Settings s;
  const double span_m = 10.0;
  try {
    Assignments source(assignments, "--set ");
    settings_table().read(s, source, Context{&span_m});
    source.finish();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (out) *out = s;
  return "";
}

}  // namespace

TEST(Table, ReadsEveryKindOfRow) {
  Settings s;
  ASSERT_EQ(refusal({"gain=4", "count=2", "colour=green", "pair=[3, 4]", "list=[1,2]", "inner.length=0.5b"}, &s), "");
  EXPECT_EQ(s.gain, 4.0);
  EXPECT_EQ(s.count, 2);
  EXPECT_EQ(s.colour, Colour::Green);
  EXPECT_EQ(s.pair, Eigen::Vector2d(3.0, 4.0));
  EXPECT_EQ(s.list, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(s.inner.length_m, 5.0) << "0.5 spans of 10 m";
}

TEST(Table, RefusalsNameTheKeyAndTheReason) {
  EXPECT_EQ(refusal({"gain=-1"}), "--set gain: must be > 0, got -1");
  EXPECT_EQ(refusal({"gain=1.5abc"}), "--set gain: expected a number, got '1.5abc'");
  EXPECT_EQ(refusal({"count=0"}), "--set count: must be >= 1, got 0");
  EXPECT_EQ(refusal({"count=11"}), "--set count: must be <= 10, got 11");
  EXPECT_EQ(refusal({"count=2.0"}), "--set count: expected an integer, got '2.0'");
  EXPECT_EQ(refusal({"colour=blue"}), "--set colour: unknown value 'blue' (valid: red, green)");
  EXPECT_EQ(refusal({"pair=[1]"}), "--set pair: expected a list of 2 numbers");
  EXPECT_EQ(refusal({"pair=[1, x]"}), "--set pair[1]: expected a number, got 'x'");
  EXPECT_EQ(refusal({"pair=[1, -1]"}), "--set pair: entries must be > 0");
  EXPECT_EQ(refusal({"list=[1, 2, 3, 4]"}), "--set list: expected 1 or count entries");
  EXPECT_EQ(refusal({"inner.length=3 m"}),
            "--set inner.length: expected a length (metres, or spans as '2.4b'), got '3 m'");
  EXPECT_EQ(refusal({"nosuch=1"}), "--set nosuch: unknown key");
  EXPECT_EQ(refusal({"gain"}), "--set gain: expected KEY=VALUE");
}

TEST(Table, WritesWhatItReads) {
  Settings s;
  s.gain = 0.1;
  s.colour = Colour::Green;
  EXPECT_EQ(settings_table().inline_yaml(s),
            "{gain: 0.1, count: 3, colour: green, pair: [1, 2], list: [5], inner: {length: 1}}");
}

TEST(Table, DescribeFlattensSectionsWithDefaults) {
  const std::vector<RowInfo> rows = settings_table().describe(Settings{});
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0].key, "gain");
  EXPECT_EQ(rows[0].range, "> 0");
  EXPECT_EQ(rows[2].range, "red|green");
  EXPECT_EQ(rows[5].key, "inner.length");
  EXPECT_EQ(rows[5].default_text, "1");
}

TEST(ParseLength, MetresOrSpans) {
  EXPECT_DOUBLE_EQ(parse_length("2.4b", 10.0), 24.0);
  EXPECT_DOUBLE_EQ(parse_length("-3", 10.0), -3.0);
  EXPECT_THROW(parse_length("3 m", 10.0), std::invalid_argument);
  EXPECT_THROW(parse_length("1.5abc", 10.0), std::invalid_argument);
  EXPECT_THROW(parse_length("b", 10.0), std::invalid_argument);
  EXPECT_THROW(parse_length("infb", 10.0), std::invalid_argument);
}
