#include "upwash/sim/run_folder.hpp"

#include "upwash/sim/formation_sim.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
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

// ---- writing as the run goes, and recovery after a kill ------------------------------------------

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

const char* const kTickFiles[] = {"poses.csv", "drag_samples.csv", "esc_commands.csv", "esc_state.csv",
                                  "drag_replies.csv"};

/// A fresh folder under the temp dir, removed at the end of the test.
struct TempDir {
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("upwash_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path path;
};

/// Writes a distributed run's folder from the in-process run, a reply beside every sample (as
/// the recorder lists them); the rows go out with one write_out() per tick, as the recorder's.
class DistributedFolder final : public sim::RunObserver {
 public:
  explicit DistributedFolder(sim::RunFolderWriter& writer) : writer_(writer) {}
  void on_pose(const sim::PoseRecord& r) override {
    if (r.tick != tick_) writer_.write_out();
    tick_ = r.tick;
    writer_.on_pose(r);
  }
  void on_sample(const sim::SampleRecord& r) override {
    writer_.on_sample(r);
    writer_.on_reply({r.tick, r.id, 1000 + r.tick, r.delta_cl, r.cost, 0, 0});
  }
  void on_command(const sim::CommandRecord& r) override { writer_.on_command(r); }
  void on_esc_state(const sim::EscStateRecord& r) override { writer_.on_esc_state(r); }

 private:
  sim::RunFolderWriter& writer_;
  std::uint64_t tick_ = 0;
};

/// Every tick row of `run` from tick `from` on, into `writer` (what a resumed recorder appends).
void write_from(sim::RunFolderWriter& writer, const sim::RecoveredRun& run, std::uint64_t from) {
  for (const auto& r : run.poses)
    if (r.tick >= from) writer.on_pose(r);
  for (const auto& r : run.samples)
    if (r.tick >= from) writer.on_sample(r);
  for (const auto& r : run.commands)
    if (r.tick >= from + 1) writer.on_command(r);
  for (const auto& r : run.states)
    if (r.tick >= from) writer.on_esc_state(r);
  for (const auto& r : run.replies)
    if (r.tick >= from) writer.on_reply(r);
  writer.close();
}

std::string summary_text(const fs::path& dir, const config::Scenario& sc, const sim::RunResult& r) {
  sim::write_summary(dir, "test", {}, sc, r);
  return read_text(dir / "summary.json");
}

/// The 3-UAV paper run, 0.3 s (300 ticks), written once for every recovery test.
class Recovery : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sc_ = new config::Scenario(config::load_scenario(UPWASH_SCENARIO_DIR "/paper-3uav.yaml"));
    sc_->duration_s = 0.3;
    full_ = new TempDir("recovery_full");
    sim::RunFolderWriter writer(full_->path, *sc_, sim::RunKind::Distributed);
    DistributedFolder folder(writer);
    sim::RunOptions o;
    o.observer = &folder;
    result_ = new sim::RunResult(sim::run_scenario(*sc_, o));
    writer.close();
  }
  static void TearDownTestSuite() {
    delete full_;
    delete result_;
    delete sc_;
  }
  /// A copy of the whole folder, to damage.
  fs::path copy(const TempDir& to) const {
    fs::copy(full_->path, to.path);
    return to.path;
  }
  /// The file `name` of the whole folder cut to its header and the rows of ticks < `ticks`.
  std::string prefix(const char* name, std::uint64_t ticks) const {
    std::istringstream in(read_text(full_->path / name));
    std::string out, line;
    const bool commands = std::string(name) == "esc_commands.csv";
    for (bool header = true; std::getline(in, line); header = false)
      if (header || std::stoull(line.substr(0, line.find(','))) - (commands ? 1 : 0) < ticks) out += line + "\n";
    return out;
  }
  /// Recovers `dir`, checks every file is the whole run's cut to the ticks recovered, resumes it
  /// (appends the rest) and checks that every file and the replayed tally are the whole run's.
  std::uint64_t recover_and_resume(const fs::path& dir) const {
    const sim::RecoveredRun got = sim::recover_run_folder(dir, *sc_);
    for (const char* name : kTickFiles) EXPECT_EQ(read_text(dir / name), prefix(name, got.ticks)) << name;
    sim::RunTally replayed(*sc_, {});
    sim::replay_run(got, *sc_, replayed);
    {
      sim::RunFolderWriter writer(dir, *sc_, sim::RunKind::Distributed, {.append = true, .calls = {}});
      write_from(writer, whole(), got.ticks);
    }
    for (const char* name : kTickFiles) EXPECT_EQ(read_text(dir / name), read_text(full_->path / name)) << name;
    const sim::RecoveredRun after = sim::recover_run_folder(dir, *sc_);
    EXPECT_EQ(after.ticks, sc_->ticks());
    sim::RunTally tally(*sc_, {});
    sim::replay_run(after, *sc_, tally);
    TempDir a("recovery_summary_a"), b("recovery_summary_b");
    fs::create_directories(a.path);
    fs::create_directories(b.path);
    EXPECT_EQ(summary_text(a.path, *sc_, tally.finish(sc_->ticks())), summary_text(b.path, *sc_, *result_));
    return got.ticks;
  }
  /// The whole run as recovered from the untouched folder.
  const sim::RecoveredRun& whole() const {
    static const sim::RecoveredRun run = sim::recover_run_folder(full_->path, *sc_);
    return run;
  }
  static config::Scenario* sc_;
  static TempDir* full_;
  static sim::RunResult* result_;
};
config::Scenario* Recovery::sc_ = nullptr;
TempDir* Recovery::full_ = nullptr;
sim::RunResult* Recovery::result_ = nullptr;

void truncate_by(const fs::path& file, std::uintmax_t bytes) { fs::resize_file(file, fs::file_size(file) - bytes); }
void append_text(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::app | std::ios::binary) << text;
}

}  // namespace

TEST_F(Recovery, AWholeFolderParsesBackToTheVeryNumbersAndTheSameTally) {
  const sim::RecoveredRun& run = whole();
  ASSERT_EQ(run.ticks, 300u);
  EXPECT_EQ(run.poses.size(), 300u * 3);
  EXPECT_EQ(run.samples.size(), 300u * 2);
  EXPECT_EQ(run.commands.size(), 300u * 2);
  EXPECT_EQ(run.replies.size(), 300u * 2);
  // Written again from the parsed rows, every file is byte-identical: each double (17 significant
  // digits) parsed back to the double written.
  TempDir again("recovery_again");
  {
    sim::RunFolderWriter writer(again.path, *sc_, sim::RunKind::Distributed);
    write_from(writer, run, 0);
  }
  for (const char* name : kTickFiles) EXPECT_EQ(read_text(again.path / name), read_text(full_->path / name)) << name;
  sim::RunTally tally(*sc_, {});
  sim::replay_run(run, *sc_, tally);
  TempDir a("recovery_tally_a"), b("recovery_tally_b");
  fs::create_directories(a.path);
  fs::create_directories(b.path);
  EXPECT_EQ(summary_text(a.path, *sc_, tally.finish(300)), summary_text(b.path, *sc_, *result_));
}

TEST_F(Recovery, ALastLineWithoutNewlineIsCutInEveryFile) {
  for (const char* name : kTickFiles) {
    TempDir dir(std::string("recovery_torn_") + name);
    truncate_by(copy(dir) / name, 5);  // the last row of tick 299 loses its end and its newline
    EXPECT_EQ(recover_and_resume(dir.path), 299u) << name;
  }
}

TEST_F(Recovery, ARowThatDoesNotParseIsCutWithEverythingAfterIt) {
  const std::string torn_rows[] = {
      "300,0.3\n",                   // too few fields (the torn row, with a newline)
      "300,0.3,leader,1,2,x3,4\n",   // a field that is not a number
      "300,0.3,nobody,1,2,3,4\n",    // an unknown aircraft
      "12,0.012,leader,1,2,3,4\n",   // out of order: a tick from the past
      "300,0.3,leader,1,2,3,4,5\n",  // too many fields
      "300,0.3,leader,1,2,3,nan\n",  // not finite
  };
  for (const std::string& row : torn_rows) {
    TempDir dir("recovery_garbage");
    const fs::path poses = copy(dir) / "poses.csv";
    const std::string text = read_text(poses);
    fs::resize_file(poses, text.rfind('\n', text.size() - 2) + 1);  // follower2's row of tick 299 is replaced
    append_text(poses, row);
    EXPECT_EQ(recover_and_resume(dir.path), 299u) << row;
  }
}

TEST_F(Recovery, ATickIsCompleteOnlyWithEveryAircraftsRow) {
  TempDir dir("recovery_partial_tick");
  const fs::path poses = copy(dir) / "poses.csv";
  // Tick 299 keeps the leader's and follower1's rows, not follower2's.
  const std::string text = read_text(poses);
  fs::resize_file(poses, text.rfind('\n', text.size() - 2) + 1);
  EXPECT_EQ(recover_and_resume(dir.path), 299u);
}

TEST_F(Recovery, TheFileThatEndsFirstSetsTheTickForEveryFile) {
  TempDir dir("recovery_shorter");
  const fs::path d = copy(dir);
  fs::resize_file(d / "esc_state.csv", prefix("esc_state.csv", 120).size());
  fs::resize_file(d / "poses.csv", prefix("poses.csv", 200).size() + 7);  // and torn within tick 200
  EXPECT_EQ(recover_and_resume(d), 120u);
}

TEST_F(Recovery, AMissingFileOrATornHeaderStartsFromTickZero) {
  {
    TempDir dir("recovery_missing");
    fs::remove(copy(dir) / "drag_replies.csv");
    EXPECT_EQ(recover_and_resume(dir.path), 0u);
  }
  {
    TempDir dir("recovery_header");
    fs::resize_file(copy(dir) / "esc_commands.csv", 6);
    EXPECT_EQ(recover_and_resume(dir.path), 0u);
  }
  {
    TempDir dir("recovery_nothing");
    EXPECT_EQ(recover_and_resume(dir.path), 0u);
  }
}

TEST_F(Recovery, KilledAtAnyByteEveryFileResumesToTheSameBytes) {
  // A kill between two write(2)s leaves each file at a row boundary of some tick, or (a kill inside
  // one write) anywhere; the files the recorder writes later in a tick lag at most one step.
  std::mt19937 random(20261218);
  for (int trial = 0; trial < 20; ++trial) {
    TempDir dir("recovery_random_" + std::to_string(trial));
    const fs::path d = copy(dir);
    const std::uint64_t tick = std::uniform_int_distribution<std::uint64_t>(1, 299)(random);
    for (const char* name : kTickFiles) {
      const std::uintmax_t lo = prefix(name, tick - 1).size(), hi = prefix(name, tick + 1).size();
      fs::resize_file(d / name, std::uniform_int_distribution<std::uintmax_t>(lo, hi)(random));
    }
    const std::uint64_t got = recover_and_resume(d);
    EXPECT_GE(got + 1, tick);
    EXPECT_LE(got, tick + 1);
  }
}

TEST_F(Recovery, AnotherScenariosFolderIsRefused) {
  TempDir dir("recovery_other");
  config::Scenario other = *sc_;
  other.duration_s = 0.4;
  const fs::path d = copy(dir);
  try {
    (void)sim::recover_run_folder(d, other);
    FAIL() << "expected a refusal";
  } catch (const sim::RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.yaml"), std::string::npos) << e.what();
  }
}

// ---- write errors (a full disk) --------------------------------------------------------------------

namespace {

/// Lets `budget` more bytes through, then fails with ENOSPC (after a partial write, as a disk does).
std::size_t g_write_budget = 0;
ssize_t write_until_full(int fd, const void* data, std::size_t bytes) {
  if (g_write_budget == 0) {
    errno = ENOSPC;
    return -1;
  }
  const std::size_t n = std::min(bytes, g_write_budget);
  g_write_budget -= n;
  return ::write(fd, data, n);
}
int fsync_fails(int) {
  errno = EIO;
  return -1;
}

}  // namespace

TEST(RunFolderErrors, AFullDiskNamesTheFileAndLeavesWholeRows) {
  const config::Scenario sc = config::paper_single_scenario();
  TempDir dir("full_disk");
  g_write_budget = 1 << 20;  // scenario.yaml and the headers go through
  sim::RunFolderWriter writer(dir.path, sc, sim::RunKind::Distributed, {.append = false, .calls = {write_until_full}});
  sim::PoseRecord r{0, 0.0, "leader", {1.0, 2.0, 3.0}, 0.5};
  writer.on_pose(r);
  writer.write_out();
  const std::string whole = read_text(dir.path / "poses.csv");
  g_write_budget = 10;  // the next tick's rows are cut 10 bytes in
  r.tick = 1;
  writer.on_pose(r);
  try {
    writer.write_out();
    FAIL() << "expected the write to fail";
  } catch (const sim::RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("poses.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOSPC)), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(dir.path / "poses.csv"), whole) << "the partly written row is cut off";
  g_write_budget = 1 << 20;
  EXPECT_THROW(writer.on_pose(r), sim::RunFolderError) << "no row after a failure";
}

TEST(RunFolderErrors, AFailedFsyncOrReplaceIsAnErrorAndKeepsTheOldFile) {
  const config::Scenario sc = config::paper_single_scenario();
  TempDir dir("failed_fsync");
  try {
    sim::RunFolderWriter writer(dir.path, sc, sim::RunKind::InProcess,
                                {.append = false, .calls = {.write = ::write, .fsync = fsync_fails}});
    FAIL() << "scenario.yaml is fsynced before the CSVs open";
  } catch (const sim::RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.yaml: fsync failed"), std::string::npos) << e.what();
  }
  fs::create_directories(dir.path);
  sim::replace_file(dir.path / "summary.json", "old\n");
  EXPECT_THROW(sim::replace_file(dir.path / "summary.json", "new\n", {.write = ::write, .fsync = fsync_fails}),
               sim::RunFolderError);
  EXPECT_EQ(read_text(dir.path / "summary.json"), "old\n");
  EXPECT_FALSE(fs::exists(dir.path / "summary.json.tmp"));
}
