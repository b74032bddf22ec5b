#include "upwash/sim/run_folder.hpp"

#include "upwash/sim/formation_sim.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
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

TEST(RunFolder, DistributedRunsAlsoKeepRepliesAndAircraft) {
  const config::Scenario sc = config::paper_single_scenario();
  const auto dir =
      std::filesystem::temp_directory_path() / ("upwash_run_folder_dds_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    sim::RunFolderWriter writer(dir, sc, sim::RunKind::Distributed);
    writer.on_reply({7, "follower1", 8, -0.25, 0.1, 0, 1});
    writer.close();
    aero::AircraftParams leader;
    leader.alpha_rad = 0.1;
    leader.lift_coefficient = 0.2;
    const aero::AircraftParams follower{
        .speed_mps = 3, .alpha_rad = 4, .lift_coefficient = 5, .span_m = 1, .area_m2 = 2, .oswald = 6};
    sim::write_aircraft(dir, {{"leader", true, "", leader}, {"follower1", false, "leader", follower}});
  }
  auto text = [&](const char* name) {
    std::ifstream in(dir / name);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(text("drag_replies.csv"),
            "tick,follower_id,request_id,delta_cl,delta_cd,status,shard\n"
            "7,follower1,8,-0.25,0.10000000000000001,0,1\n");
  EXPECT_EQ(text("aircraft.csv"),
            "id,role,leader_id,span_m,area_m2,speed_mps,alpha_rad,lift_coefficient,oswald\n"
            "leader,leader,,9.1440000000000001,27.870899999999999,152,0.10000000000000001,0.20000000000000001,"
            "0.94999999999999996\n"
            "follower1,follower,leader,1,2,3,4,5,6\n");
  std::filesystem::remove_all(dir);
}

TEST(RunFolder, InProcessRunsHaveNoReplies) {
  const config::Scenario sc = config::paper_single_scenario();
  const auto dir =
      std::filesystem::temp_directory_path() / ("upwash_run_folder_sim_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  sim::RunFolderWriter writer(dir, sc);
  EXPECT_FALSE(std::filesystem::exists(dir / "drag_replies.csv"));
  EXPECT_THROW(writer.on_reply({}), std::logic_error);
  writer.close();
  std::filesystem::remove_all(dir);
}
