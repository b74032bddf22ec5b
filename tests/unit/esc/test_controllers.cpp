// The controller registry: words, parameters and factories of every registered controller.
#include "upwash/esc/controllers.hpp"

#include <gtest/gtest.h>

using namespace upwash::esc;

TEST(Controllers, EveryRegisteredControllerIsMadeUnderItsWord) {
  ASSERT_EQ(controller_types().size(), 4u);
  ControllerSettings settings;
  EXPECT_EQ(settings.chosen(), "nr") << "the first registered is the default";
  for (const ControllerType& type : controller_types()) {
    settings.choose(type.word);
    EXPECT_EQ(settings.chosen(), type.word);
    EXPECT_EQ(settings.make(EnvelopeLimits{}, 1e-3)->name(), type.word);
  }
}

TEST(Controllers, ParametersAreReachedByTheirType) {
  ControllerSettings settings;
  settings.params<ClassicEkfParams>().gain = 7.0;
  settings.choose<ClassicEkfParams>();
  EXPECT_TRUE(settings.chosen_is<ClassicEkfParams>());
  EXPECT_FALSE(settings.chosen_is<NewtonRaphsonParams>());
  EXPECT_EQ(settings.chosen(), "classic");
  const ControllerSettings copy = settings;
  EXPECT_EQ(copy.params<ClassicEkfParams>().gain, 7.0);
  EXPECT_EQ(copy.params<NewtonRaphsonParams>().gamma, NewtonRaphsonParams{}.gamma);
}

TEST(Controllers, UnknownWordListsTheRegisteredOnes) {
  ControllerSettings settings;
  try {
    settings.choose("pid");
    FAIL() << "pid accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown value 'pid' (valid: nr, classic, perturbation, qls)");
  }
  EXPECT_EQ(settings.chosen(), "nr") << "a refused word leaves the choice";
}

TEST(Controllers, InvalidParametersAreRefusedByTheFactory) {
  ControllerSettings settings;
  settings.params<NewtonRaphsonParams>().filter.differences = 0;
  EXPECT_THROW(settings.make(EnvelopeLimits{}, 1e-3), std::invalid_argument);
}

TEST(Controllers, TablesReadTheFilterConfigTheControllersHold) {
  const auto rows = newton_raphson_table().describe(NewtonRaphsonParams{});
  bool has_q = false;
  for (const auto& r : rows) has_q = has_q || (r.key == "q_diag" && r.default_text == "[1e-09, 1e-09, 1e-13, 1e-13]");
  EXPECT_TRUE(has_q);
  const auto classic = classic_ekf_table().describe(ClassicEkfParams{});
  EXPECT_EQ(classic.front().key, "gain");
}
