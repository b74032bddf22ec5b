#include "profile.hpp"

#include "upwash/dds/participant.hpp"
#include "upwash/program/paths.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

namespace fs = std::filesystem;
using upwash::launch::select_dds_profile;

namespace {

const std::string kVariable(upwash::dds::vendor_profile_variable());

/// The vendor's profile variable now, or nothing when unset.
std::optional<std::string> variable() {
  const char* value = std::getenv(kVariable.c_str());
  return value == nullptr ? std::nullopt : std::optional<std::string>(value);
}

/// A data folder holding dds/<vendor>-loopback.xml (or not), removed afterwards; the variable
/// is unset at the start of each test and restored at the end.
class SelectDdsProfile : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_ = variable();
    unsetenv(kVariable.c_str());
    data_ = fs::temp_directory_path() / ("upwash-test-profile-" + std::to_string(getpid()));
    fs::create_directories(data_ / "dds");
  }
  void TearDown() override {
    fs::remove_all(data_);
    if (saved_)
      setenv(kVariable.c_str(), saved_->c_str(), 1);
    else
      unsetenv(kVariable.c_str());
  }
  fs::path ship() {
    const fs::path shipped = data_ / "dds" / (std::string(upwash::dds::vendor_name()) + "-loopback.xml");
    std::ofstream(shipped) << "<profile/>\n";
    return shipped;
  }
  fs::path data_;
  std::optional<std::string> saved_;
};

}  // namespace

TEST_F(SelectDdsProfile, DefaultIsTheShippedProfile) {
  const fs::path shipped = ship();
  select_dds_profile("", data_);
  EXPECT_EQ(variable(), upwash::dds::vendor_profile_value(shipped.string()));
}

TEST_F(SelectDdsProfile, TheEnvironmentsProfileWins) {
  ship();
  setenv(kVariable.c_str(), "mine", 1);
  select_dds_profile("", data_);
  EXPECT_EQ(variable(), "mine");
}

TEST_F(SelectDdsProfile, NoneMeansTheVendorsDefaults) {
  setenv(kVariable.c_str(), "mine", 1);
  select_dds_profile("none", data_);
  EXPECT_EQ(variable(), std::nullopt);
}

TEST_F(SelectDdsProfile, AGivenProfileIsMadeAbsolute) {
  setenv(kVariable.c_str(), "mine", 1);
  select_dds_profile("given.xml", data_);
  EXPECT_EQ(variable(), upwash::dds::vendor_profile_value(fs::absolute("given.xml").string()));
}

TEST_F(SelectDdsProfile, AMissingShippedProfileIsRefused) {
  EXPECT_THROW(select_dds_profile("", data_), upwash::program::MissingData);
  EXPECT_EQ(variable(), std::nullopt);
}

// A Cyclone DDS configuration in a run with Fast DDS processes must keep its participants free of
// multicast locators (docs/DDS-NOTES.md, "Foreign participants"): the last AllowMulticast wins.
using upwash::launch::cyclone_multicast_problem;

TEST(CycloneMulticastProblem, TheShippedProfileHasNone) {
  const std::string shipped = std::string("file://") + UPWASH_SOURCE_DIR + "/deploy/dds/cyclonedds-loopback.xml";
  EXPECT_EQ(cyclone_multicast_problem(shipped), "");
  EXPECT_EQ(cyclone_multicast_problem(std::string(UPWASH_SOURCE_DIR) + "/deploy/dds/cyclonedds-loopback.xml"), "");
}

TEST(CycloneMulticastProblem, FalseOrSpdpOnly) {
  EXPECT_EQ(cyclone_multicast_problem("<General><AllowMulticast>false</AllowMulticast></General>"), "");
  EXPECT_EQ(cyclone_multicast_problem("<General><allowmulticast> SPDP </></General>"), "");
  EXPECT_NE(cyclone_multicast_problem("<General><AllowMulticast>spdp,asm</AllowMulticast></General>"), "");
  EXPECT_NE(cyclone_multicast_problem("<General><AllowMulticast>default</AllowMulticast></General>"), "");
  // Not set: upwash's Cyclone backend applies spdp before the user's configuration.
  EXPECT_EQ(cyclone_multicast_problem("<Tracing><Category>discovery</Category></Tracing>"), "");
  EXPECT_EQ(cyclone_multicast_problem(""), "");
}

TEST(CycloneMulticastProblem, TheLastItemWins) {
  const std::string shipped = std::string("file://") + UPWASH_SOURCE_DIR + "/deploy/dds/cyclonedds-loopback.xml";
  EXPECT_NE(cyclone_multicast_problem(shipped + ",<General><AllowMulticast>true</AllowMulticast></General>"), "");
  EXPECT_EQ(cyclone_multicast_problem("<General><AllowMulticast>true</AllowMulticast></General>, " + shipped), "");
}

TEST(CycloneMulticastProblem, AFileThatDoesNotOpenIsAProblem) {
  EXPECT_NE(cyclone_multicast_problem("file:///nonexistent/upwash-cyclone.xml"), "");
}

TEST(MixedVendorRefusal, NoneAndAMulticastCycloneConfigurationAreRefused) {
  const char* saved = std::getenv("CYCLONEDDS_URI");
  const std::optional<std::string> restore = saved ? std::optional<std::string>(saved) : std::nullopt;
  const std::string shipped = std::string("file://") + UPWASH_SOURCE_DIR + "/deploy/dds/cyclonedds-loopback.xml";
  setenv("CYCLONEDDS_URI", shipped.c_str(), 1);
  EXPECT_EQ(upwash::launch::mixed_vendor_refusal(""), "");
  EXPECT_NE(upwash::launch::mixed_vendor_refusal("none"), "");
  setenv("CYCLONEDDS_URI", "<General><AllowMulticast>default</AllowMulticast></General>", 1);
  EXPECT_NE(upwash::launch::mixed_vendor_refusal(""), "");
  setenv("CYCLONEDDS_URI", "<Discovery><ParticipantIndex>auto</ParticipantIndex></Discovery>", 1);
  EXPECT_EQ(upwash::launch::mixed_vendor_refusal(""), "");  // the backend's default, spdp
  unsetenv("CYCLONEDDS_URI");
  EXPECT_EQ(upwash::launch::mixed_vendor_refusal(""), "");
  if (restore) setenv("CYCLONEDDS_URI", restore->c_str(), 1);
}
