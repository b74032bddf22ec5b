#include "upwash/program/version.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

using upwash::program::build_info;
using upwash::program::BuildInfo;
using upwash::program::version_text;

namespace {

// Plain character checks rather than std::regex: GCC 12's -Wmaybe-uninitialized fires inside
// <regex> under ASan, and the sanitizer build treats warnings as errors.

/// "MAJOR.MINOR.PATCH", each a run of digits.
bool is_dotted_version(std::string_view v) {
  int parts = 0;
  std::size_t start = 0;
  while (start <= v.size()) {
    const std::size_t dot = std::min(v.find('.', start), v.size());
    const std::string_view part = v.substr(start, dot - start);
    if (part.empty() ||
        !std::all_of(part.begin(), part.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      return false;
    ++parts;
    start = dot + 1;
  }
  return parts == 3;
}

/// Twelve lower-case hexadecimal digits.
bool is_short_revision(std::string_view r) {
  return r.size() == 12 && std::all_of(r.begin(), r.end(), [](char c) {
           return std::isdigit(static_cast<unsigned char>(c)) || (c >= 'a' && c <= 'f');
         });
}

}  // namespace

TEST(ProgramVersion, FactsAreThoseCMakeConfigured) {
  EXPECT_EQ(build_info().project_version, UPWASH_EXPECTED_VERSION);
  EXPECT_EQ(build_info().dds_vendor, UPWASH_EXPECTED_VENDOR);
  if (build_info().dds_vendor != "none") {
    EXPECT_TRUE(is_dotted_version(build_info().dds_version)) << build_info().dds_version;
  }
  const std::string rev(build_info().git_revision);
  EXPECT_TRUE(rev == "unknown" || is_short_revision(rev)) << rev;
}

TEST(ProgramVersion, TheCheckersRefuseWhatIsNotAVersion) {
  EXPECT_TRUE(is_dotted_version("2.9.1"));
  EXPECT_FALSE(is_dotted_version("2.9"));
  EXPECT_FALSE(is_dotted_version("2.9.x"));
  EXPECT_FALSE(is_dotted_version("2..1"));
  EXPECT_TRUE(is_short_revision("b91ae0ef1c26"));
  EXPECT_FALSE(is_short_revision("B91AE0EF1C26"));
  EXPECT_FALSE(is_short_revision("b91ae0ef1c2"));
}

TEST(ProgramVersion, TextIsThreeLinesNamingTheProgram) {
  const BuildInfo& b = build_info();
  std::string vendor(b.dds_vendor);
  if (!b.dds_version.empty()) vendor.append(" ").append(b.dds_version);
  const std::string expected = "upwash-test " + std::string(b.project_version) + "\nDDS vendor: " + vendor +
                               "\ngit revision: " + std::string(b.git_revision);
  EXPECT_EQ(version_text("upwash-test"), expected);
}
