// WakeOptions: every option settable by name, bad values refused with a message naming the option.
#include "upwash/aero/wake_model.hpp"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>

namespace {

using upwash::aero::WakeModel;
using upwash::aero::WakeOptions;

// The message of the std::invalid_argument that set(name, value) throws ("" if it does not throw).
std::string refusal(const std::string& name, const std::string& value) {
  WakeOptions options;
  try {
    options.set(name, value);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(WakeOptions, EveryOptionIsSettableByName) {
  WakeOptions o;
  o.set("strength", "literal");
  o.set("signs", "printed");
  o.set("axes", "body");
  o.set("placement", "midpoints");
  o.set("core_radius_b", "0.1");
  o.set("kappa", "0.9");
  o.set("mu", "1.2");
  o.set("lift_slope", "4.5");
  o.set("lift_slope_unit", "rad");
  o.set("stations", "11");
  o.set("follower_span_b", "0.75");
  o.set("quadrature_nodes", "40");
  EXPECT_EQ(o.strength, WakeOptions::Strength::LiteralGamma);
  EXPECT_EQ(o.signs, WakeOptions::Signs::Printed);
  EXPECT_EQ(o.axes, WakeOptions::Axes::Body);
  EXPECT_EQ(o.placement, WakeOptions::Placement::Midpoints);
  EXPECT_DOUBLE_EQ(o.core_radius_b, 0.1);
  EXPECT_DOUBLE_EQ(o.kappa, 0.9);
  EXPECT_DOUBLE_EQ(o.mu, 1.2);
  EXPECT_DOUBLE_EQ(o.lift_slope, 4.5);
  EXPECT_EQ(o.lift_slope_unit, WakeOptions::ClaUnit::PerRadian);
  EXPECT_EQ(o.stations, 11);
  EXPECT_DOUBLE_EQ(o.follower_span_b, 0.75);
  EXPECT_EQ(o.quadrature_nodes, 40);
  // And back to the defaults' words.
  o.set("strength", "trailing");
  o.set("signs", "biot-savart");
  o.set("axes", "wind");
  o.set("placement", "tip-to-tip");
  o.set("lift_slope_unit", "deg");
  EXPECT_EQ(o.strength, WakeOptions::Strength::TrailingDensity);
  EXPECT_EQ(o.signs, WakeOptions::Signs::BiotSavart);
  EXPECT_EQ(o.axes, WakeOptions::Axes::Wind);
  EXPECT_EQ(o.placement, WakeOptions::Placement::TipToTip);
  EXPECT_EQ(o.lift_slope_unit, WakeOptions::ClaUnit::PerDegree);
  EXPECT_NO_THROW(WakeModel{o});
}

TEST(WakeOptions, NamesCoverEveryField) {
  // 12 fields in WakeOptions; each one has a name, and describe() shows it with its value.
  const auto names = WakeOptions::names();
  EXPECT_EQ(names.size(), 12u);
  WakeOptions o;
  o.set("stations", "9");
  const auto lines = o.describe();
  ASSERT_EQ(lines.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(lines[i].rfind(names[i] + " = ", 0), 0u) << lines[i];
  bool found = false;
  for (const auto& line : lines) found = found || line.rfind("stations = 9 ", 0) == 0;
  EXPECT_TRUE(found);
}

TEST(WakeOptions, UnknownNameListsValidOnes) {
  const std::string message = refusal("core_radius", "0.1");
  EXPECT_NE(message.find("'core_radius'"), std::string::npos) << message;
  EXPECT_NE(message.find("core_radius_b"), std::string::npos) << message;
  EXPECT_NE(message.find("quadrature_nodes"), std::string::npos) << message;
}

TEST(WakeOptions, BadValuesAreRefusedNamingTheOption) {
  const std::map<std::string, std::vector<std::string>> bad{
      {"strength", {"Trailing", "gamma", ""}},
      {"signs", {"biot_savart", "printed "}},
      {"axes", {"stability"}},
      {"placement", {"tip2tip"}},
      {"lift_slope_unit", {"degree", "1/rad"}},
      {"core_radius_b", {"-0.01", "nan", "inf", "0.1m", "", "abc"}},
      {"kappa", {"-1", "nan", "-inf"}},
      {"mu", {"-0.5", "NaN"}},
      {"lift_slope", {"0", "-0.0489", "inf"}},
      {"stations", {"0", "-3", "2.5", "many", "99999999999"}},
      {"follower_span_b", {"0", "-1", "nan"}},
      {"quadrature_nodes", {"-2", "1", "7", "100000", "2.0"}},
  };
  for (const auto& [name, values] : bad) {
    for (const auto& value : values) {
      const std::string message = refusal(name, value);
      EXPECT_NE(message.find("'" + name + "'"), std::string::npos)
          << name << " = '" << value << "' gave: '" << message << "'";
    }
  }
  // The reason is in the message.
  EXPECT_NE(refusal("stations", "0").find(">= 1"), std::string::npos);
  EXPECT_NE(refusal("core_radius_b", "-0.01").find(">= 0"), std::string::npos);
  EXPECT_NE(refusal("kappa", "nan").find("finite"), std::string::npos);
  EXPECT_NE(refusal("axes", "stability").find("wind, body"), std::string::npos);
}

TEST(WakeOptions, RefusedValueLeavesOptionsUnchanged) {
  WakeOptions o;
  o.set("stations", "5");
  EXPECT_THROW(o.set("stations", "0"), std::invalid_argument);
  EXPECT_EQ(o.stations, 5);
}

TEST(WakeOptions, ValidateCatchesFieldsSetDirectly) {
  WakeOptions o;
  o.stations = 0;
  EXPECT_THROW(WakeModel{o}, std::invalid_argument);
  o = WakeOptions{};
  o.core_radius_b = -1.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = WakeOptions{};
  o.quadrature_nodes = 3;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_NO_THROW(WakeOptions{}.validate());
}

}  // namespace

TEST(WakeOptions, NumbersAreParsedStrictly) {
  EXPECT_NE(refusal("kappa", "1.5abc").find("expected a number, got '1.5abc'"), std::string::npos);
  EXPECT_NE(refusal("kappa", " 1").find("expected a number"), std::string::npos);
  EXPECT_NE(refusal("stations", "11x").find("expected an integer, got '11x'"), std::string::npos);
}

TEST(WakeOptions, TheTableIsWhatSetDescribeAndNamesUse) {
  EXPECT_EQ(upwash::aero::wake_options_table().keys(), WakeOptions::names());
  WakeOptions o;
  o.set("axes", "body");
  const upwash::params::Row<WakeOptions>* row = upwash::aero::wake_options_table().find("axes");
  ASSERT_NE(row, nullptr);
  EXPECT_EQ(row->show(o), "body");
  EXPECT_EQ(row->range, "wind|body");
}
