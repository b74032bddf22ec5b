// ServiceCli: the common flags and the mapping of failures to exit codes and one-line messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "child.hpp"
#include "upwash/dds/error.hpp"
#include "upwash/service/cli.hpp"

namespace upwash::service {
namespace {

using testing::ScenarioFile;

/// Runs a ServiceCli with `args`; returns the exit code, stderr in `err`, stdout in `out`.
int run_cli(std::vector<std::string> args, const std::function<int(const ServiceContext&)>& body, std::string& err,
            std::string* out = nullptr) {
  ServiceCli cli("upwash-test", "a test service");
  std::string id;
  cli.app().add_option("--id", id, "an id");
  args.insert(args.begin(), "upwash-test");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStderr();
  if (out) ::testing::internal::CaptureStdout();
  const int code = cli.run(static_cast<int>(argv.size()), argv.data(), body);
  if (out) *out = ::testing::internal::GetCapturedStdout();
  err = ::testing::internal::GetCapturedStderr();
  return code;
}

long lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

int never_called(const ServiceContext&) {
  ADD_FAILURE() << "the service body ran";
  return 0;
}

const ScenarioFile& good_scenario() {
  static const ScenarioFile file(config::to_yaml(config::paper_single_scenario()));
  return file;
}

TEST(ServiceCli, GivesTheBodyTheLoadedScenarioAndDomainAndReturnsItsCode) {
  std::string err;
  int seen_domain = -1;
  std::string seen_leader;
  const int code = run_cli(
      {"--scenario", good_scenario().str(), "--domain", "17"},
      [&](const ServiceContext& ctx) {
        seen_domain = ctx.domain;
        seen_leader = ctx.scenario.leaders.front().id;
        EXPECT_EQ(ctx.program, "upwash-test");
        return 7;
      },
      err);
  EXPECT_EQ(code, 7);
  EXPECT_EQ(seen_domain, 17);
  EXPECT_EQ(seen_leader, config::paper_single_scenario().leaders.front().id);
  EXPECT_EQ(err, "");
}

TEST(ServiceCli, HelpExitsZeroWithoutRunning) {
  std::string err, out;
  EXPECT_EQ(run_cli({"--help"}, never_called, err, &out), kExitOk);
  EXPECT_NE(out.find("--scenario"), std::string::npos) << out;
  EXPECT_NE(out.find("--domain"), std::string::npos) << out;
  EXPECT_NE(out.find("--id"), std::string::npos) << out;
}

TEST(ServiceCli, BadArgumentsExitTwoWithOneLine) {
  const std::vector<std::vector<std::string>> cases = {
      {},                                                          // --scenario missing
      {"--scenario", good_scenario().str(), "--bogus"},            // unknown flag
      {"--scenario", good_scenario().str(), "--domain", "233"},    // out of range
      {"--scenario", good_scenario().str(), "--domain", "seven"},  // not a number
  };
  for (const auto& args : cases) {
    std::string err;
    EXPECT_EQ(run_cli(args, never_called, err), kExitUsage) << ::testing::PrintToString(args);
    EXPECT_EQ(lines(err), 1) << err;
    EXPECT_EQ(err.rfind("upwash-test: ", 0), 0U) << err;
  }
}

TEST(ServiceCli, ABadScenarioExitsTwoNamingFileAndKey) {
  const ScenarioFile bad("name: x\ndt_s: -1\nfollowers:\n  - start: [-3b, 2b, 0]\n");
  std::string err;
  EXPECT_EQ(run_cli({"--scenario", bad.str()}, never_called, err), kExitUsage);
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find(bad.str() + ": dt_s"), std::string::npos) << err;
  EXPECT_EQ(run_cli({"--scenario", "/nonexistent/scenario.yaml"}, never_called, err), kExitUsage);
  EXPECT_NE(err.find("/nonexistent/scenario.yaml"), std::string::npos) << err;
}

TEST(ServiceCli, FailuresOfTheBodyMapToExitCodes) {
  struct Case {
    std::function<int(const ServiceContext&)> body;
    int code;
    std::string text;
  };
  const std::vector<Case> cases = {
      {[](const ServiceContext&) -> int { throw UsageError("--id x: no such aircraft"); }, kExitUsage,
       "upwash-test: --id x: no such aircraft"},
      {[](const ServiceContext&) -> int { throw dds::Error("creating a reader: refused"); }, kExitFailure,
       "upwash-test: DDS error: creating a reader: refused"},
      {[](const ServiceContext&) -> int { throw std::runtime_error("disk full"); }, kExitFailure,
       "upwash-test: disk full"},
  };
  for (const Case& c : cases) {
    std::string err;
    EXPECT_EQ(run_cli({"--scenario", good_scenario().str()}, c.body, err), c.code) << c.text;
    EXPECT_EQ(lines(err), 1) << err;
    EXPECT_EQ(err.rfind(c.text, 0), 0U) << err;
  }
}

}  // namespace
}  // namespace upwash::service
