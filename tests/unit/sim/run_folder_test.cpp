#include "upwash/sim/run_folder.hpp"

#include "upwash/sim/formation_sim.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>
#include <nlohmann/json.hpp>

using namespace upwash;

TEST(RunFolder, WritesEveryFileWithTheDocumentedHeaders) {
  config::Scenario sc = config::paper_single_scenario();
  sc.duration_s = 0.05;
  const auto dir = std::filesystem::temp_directory_path() / ("upwash_run_folder_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    sim::RunFolderWriter writer(dir, sc);
    sim::RunOptions o;
    o.observer = &writer;
    const sim::RunResult r = sim::run_scenario(sc, o);
    writer.close();
    sim::write_summary(dir, "in-process", {{"upwash-lab", 42, 0}}, sc, r);
  }
  auto first_line = [&](const char* name) {
    std::ifstream in(dir / name);
    std::string line;
    std::getline(in, line);
    return line;
  };
  EXPECT_EQ(first_line("poses.csv").rfind("tick,t,id,x,y,z", 0), 0u);
  EXPECT_EQ(first_line("drag_samples.csv").rfind("tick,t,id,", 0), 0u);
  std::ifstream poses(dir / "poses.csv");
  int lines = 0;
  for (std::string l; std::getline(poses, l);) ++lines;
  EXPECT_EQ(lines, 1 + 50 * 2) << "header + 50 ticks x (leader + follower)";
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  EXPECT_EQ(j["vendor"], "in-process");
  EXPECT_EQ(j["processes"][0]["pid"], 42);
  ASSERT_TRUE(j["followers"].contains("follower1"));
  EXPECT_EQ(j["followers"]["follower1"]["final_offset_b"].size(), 3u);
  EXPECT_TRUE(j["followers"]["follower1"]["converged"].is_boolean());
  const config::Scenario back = config::load_scenario((dir / "scenario.yaml").string());
  EXPECT_EQ(config::to_yaml(back), config::to_yaml(sc));
  std::filesystem::remove_all(dir);
}

TEST(RunFolder, UnwritableFolderIsRefusedWithItsPath) {
  const config::Scenario sc = config::paper_single_scenario();
  try {
    sim::RunFolderWriter writer("/proc/upwash-cannot-write-here", sc);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/upwash-cannot-write-here"), std::string::npos);
  }
}
