#include "upwash/program/version.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>

using upwash::program::build_info;
using upwash::program::BuildInfo;
using upwash::program::version_text;

TEST(ProgramVersion, FactsAreThoseCMakeConfigured) {
  EXPECT_EQ(build_info().project_version, UPWASH_EXPECTED_VERSION);
  EXPECT_EQ(build_info().dds_vendor, UPWASH_EXPECTED_VENDOR);
  if (build_info().dds_vendor != "none") {
    EXPECT_TRUE(std::regex_match(std::string(build_info().dds_version), std::regex(R"(\d+\.\d+\.\d+)")))
        << build_info().dds_version;
  }
  const std::string rev(build_info().git_revision);
  EXPECT_TRUE(rev == "unknown" || std::regex_match(rev, std::regex("[0-9a-f]{12}"))) << rev;
}

TEST(ProgramVersion, TextIsThreeLinesNamingTheProgram) {
  const BuildInfo& b = build_info();
  const std::string text = version_text("upwash-test");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(text, m, std::regex("upwash-test (.+)\nDDS vendor: (.+)\ngit revision: (.+)"))) << text;
  EXPECT_EQ(m[1].str(), b.project_version);
  std::string vendor(b.dds_vendor);
  if (!b.dds_version.empty()) vendor.append(" ").append(b.dds_version);
  EXPECT_EQ(m[2].str(), vendor);
  EXPECT_EQ(m[3].str(), b.git_revision);
}
