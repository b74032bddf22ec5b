// InvalidData: every dropped sample counted, the first of each kind logged once, totals at exit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>

#include "upwash/service/invalid_data.hpp"

namespace upwash::service {
namespace {

using dds::Topic;

std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) text.append(buffer, n);
  return text;
}

long lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

class InvalidDataTest : public ::testing::Test {
 protected:
  void SetUp() override {
    log_ = std::tmpfile();
    ASSERT_NE(log_, nullptr);
  }
  void TearDown() override { std::fclose(log_); }
  std::FILE* log_ = nullptr;
};

TEST_F(InvalidDataTest, CountsEverySampleAndLogsOnlyTheFirstOfEachKind) {
  InvalidData invalid("upwash-test test/0", log_);
  int details_built = 0;
  for (int i = 0; i < 5; ++i)
    invalid.drop(Invalid::non_finite, Topic::Pose, [&] {
      ++details_built;
      return "leader tick " + std::to_string(i);
    });
  invalid.drop(Invalid::non_finite, Topic::DragSample, [&] {
    ++details_built;
    return std::string("follower1 tick 3");
  });
  invalid.drop(Invalid::past_tick, Topic::Pose, [&] {
    ++details_built;
    return std::string("leader tick 0");
  });

  EXPECT_EQ(invalid.count(Invalid::non_finite, Topic::Pose), 5U);
  EXPECT_EQ(invalid.count(Invalid::non_finite, Topic::DragSample), 1U);
  EXPECT_EQ(invalid.count(Invalid::past_tick, Topic::Pose), 1U);
  EXPECT_EQ(invalid.count(Invalid::unknown_id, Topic::Pose), 0U);
  EXPECT_EQ(invalid.total(), 7U);
  EXPECT_EQ(details_built, 3) << "the detail text is built for the first of each kind only";

  const std::string text = contents(log_);
  EXPECT_EQ(lines(text), 3) << text;
  EXPECT_NE(text.find("upwash-test test/0: dropped upwash/Pose sample (non-finite value): leader tick 0;"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("upwash/DragSample sample (non-finite value): follower1 tick 3"), std::string::npos) << text;
  EXPECT_NE(text.find("upwash/Pose sample (tick from the past): leader tick 0"), std::string::npos) << text;
  EXPECT_EQ(text.find("leader tick 1"), std::string::npos) << "only the first of a kind is logged:\n" << text;
}

TEST_F(InvalidDataTest, ReportPrintsOneLinePerKindWithItsCount) {
  InvalidData invalid("upwash-test test/1", log_);
  for (int i = 0; i < 4; ++i) invalid.drop(Invalid::unknown_id, Topic::DragRequest, [] { return std::string("x"); });
  invalid.drop(Invalid::late, Topic::DragReply, [] { return std::string("y"); });
  const long logged = lines(contents(log_));
  invalid.report();
  const std::string text = contents(log_);
  EXPECT_EQ(lines(text) - logged, 2) << text;
  EXPECT_NE(text.find("upwash-test test/1: dropped 4 upwash/DragRequest samples (id not in the scenario)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("dropped 1 upwash/DragReply samples (too late)"), std::string::npos) << text;
}

TEST_F(InvalidDataTest, ReportIsSilentWhenNothingWasDropped) {
  InvalidData invalid("upwash-test test/2", log_);
  invalid.report();
  EXPECT_EQ(contents(log_), "");
  EXPECT_EQ(invalid.total(), 0U);
}

TEST(InvalidReasons, EachHasItsOwnDescription) {
  std::set<std::string_view> seen;
  for (std::size_t r = 0; r < kInvalidKinds; ++r) {
    const std::string_view text = describe(static_cast<Invalid>(r));
    EXPECT_FALSE(text.empty());
    EXPECT_TRUE(seen.insert(text).second) << "duplicate description " << text;
  }
}

}  // namespace
}  // namespace upwash::service
