#include "upwash/program/paths.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace fs = std::filesystem;
using upwash::program::data_dir;
using upwash::program::program_dir;

TEST(ProgramPaths, ProgramDirHoldsTheRunningProgram) {
  EXPECT_TRUE(program_dir().is_absolute());
  EXPECT_TRUE(fs::exists(program_dir() / "upwash_program_tests")) << program_dir();
}

TEST(ProgramPaths, DataDirIsShareUpwashBesideTheProgramsFolder) {
  EXPECT_EQ(data_dir("/opt/upwash-fastdds/bin"), fs::path("/opt/upwash-fastdds/share/upwash"));
  EXPECT_EQ(data_dir("/tmp/p/bin/"), fs::path("/tmp/p/share/upwash"));
  EXPECT_EQ(data_dir(), data_dir(program_dir()));
}

TEST(ProgramPaths, BuildTreeMirrorsTheInstallLayout) {
  // Every program of the build tree is in build/services/<folder>/, so they share one data
  // folder, build/services/share/upwash, which the configure step links to the source folders.
  const fs::path services = program_dir().parent_path().parent_path().parent_path() / "services";
  const fs::path data = data_dir(services / "lab");
  EXPECT_EQ(data, services / "share" / "upwash");
  EXPECT_TRUE(fs::exists(data / "scenarios" / "paper-3uav.yaml")) << data;
  EXPECT_TRUE(fs::exists(data / "plots" / "plot_run.py")) << data;
  EXPECT_TRUE(fs::exists(data / "dds" / "fastdds-loopback.xml")) << data;
}

TEST(ProgramPaths, AMissingDataFileIsNamed) {
  try {
    upwash::program::data_path("no/such/file.yaml");
    FAIL() << "no exception";
  } catch (const upwash::program::MissingData& e) {
    EXPECT_NE(std::string(e.what()).find((data_dir() / "no/such/file.yaml").string()), std::string::npos) << e.what();
  }
}
