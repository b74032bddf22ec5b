// upwash_dds_peer: the other process of the DDS tests.
//
//   echo         --domain D --count N         takes every message type from partition
//                                             "ping" and writes it back to "pong";
//                                             exits 0 after N samples
//   publish-pose --domain D --id ID --period-ms P [--deadline-ms X] [--lease-ms L]
//                                             writes a Pose every P ms until killed
//   formation    --domain D --id ID --expect N publishes its AircraftInfo and exits 0
//                                             once all N aircraft (itself included)
//                                             have seen each other
//   --timeout-s T (default 20): give up and exit 1.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "samples.hpp"
#include "upwash/dds/dds.hpp"

namespace {

using namespace std::chrono_literals;
using namespace upwash::dds;
using Clock = std::chrono::steady_clock;

struct Arguments {
  std::string mode;
  int domain = -1;
  std::string id = "peer";
  int count = 0;
  int expect = 0;
  int period_ms = 10;
  int deadline_ms = 0;
  int lease_ms = 0;  // QosOptions::liveliness_lease: 0 is infinite, the default
  int timeout_s = 20;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  if (argc < 2) throw std::runtime_error("usage: upwash_dds_peer echo|publish-pose|formation --domain D ...");
  a.mode = argv[1];
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string_view flag = argv[i];
    const std::string value = argv[i + 1];
    if (flag == "--domain")
      a.domain = std::stoi(value);
    else if (flag == "--id")
      a.id = value;
    else if (flag == "--count")
      a.count = std::stoi(value);
    else if (flag == "--expect")
      a.expect = std::stoi(value);
    else if (flag == "--period-ms")
      a.period_ms = std::stoi(value);
    else if (flag == "--deadline-ms")
      a.deadline_ms = std::stoi(value);
    else if (flag == "--lease-ms")
      a.lease_ms = std::stoi(value);
    else if (flag == "--timeout-s")
      a.timeout_s = std::stoi(value);
    else
      throw std::runtime_error("unknown flag " + std::string(flag));
  }
  if (a.domain < 0) throw std::runtime_error("--domain is required");
  return a;
}

QosOptions qos_of(const Arguments& a) {
  return {.deadline = std::chrono::milliseconds{a.deadline_ms},
          .liveliness_lease = std::chrono::milliseconds{a.lease_ms}};
}

// Echoes one message type: a reader on "ping", a writer on "pong".
struct Echo {
  virtual ~Echo() = default;
  virtual ReaderBase& input() = 0;
  virtual int forward() = 0;
  virtual void flush() = 0;
};

template <class Msg>
struct EchoOf final : Echo {
  explicit EchoOf(const Participant& p) : in(p, {.partition = "ping"}), out(p, {.partition = "pong"}) {}
  ReaderBase& input() override { return in; }
  int forward() override {
    int n = 0;
    for (const Msg& m : in.take()) {
      out.wait_for_matched(1, 10s);  // matched is not ready: do not write into the void
      out.write(m);
      ++n;
    }
    return n;
  }
  void flush() override { out.wait_for_acknowledgments(5s); }
  Reader<Msg> in;
  Writer<Msg> out;
};

int run_echo(const Arguments& a) {
  Participant participant(ParticipantOptions{.domain_id = a.domain, .name = "peer/echo", .qos = qos_of(a)});
  std::vector<std::unique_ptr<Echo>> echoes;
  upwash::dds::testing::for_each_message(
      [&]<class Msg>() { echoes.push_back(std::make_unique<EchoOf<Msg>>(participant)); });
  WaitSet waitset(participant);
  for (auto& echo : echoes) waitset.attach(echo->input());
  const auto give_up = Clock::now() + std::chrono::seconds{a.timeout_s};
  int echoed = 0;
  while (echoed < a.count && Clock::now() < give_up) {
    waitset.wait(50ms);
    for (auto& echo : echoes) echoed += echo->forward();
  }
  for (auto& echo : echoes) echo->flush();
  if (echoed != a.count) std::fprintf(stderr, "peer echo: echoed %d of %d samples\n", echoed, a.count);
  return echoed == a.count ? 0 : 1;
}

int run_publish_pose(const Arguments& a) {
  Participant participant(ParticipantOptions{.domain_id = a.domain, .name = "peer/" + a.id, .qos = qos_of(a)});
  Writer<Pose> writer(participant);
  const auto give_up = Clock::now() + std::chrono::seconds{a.timeout_s};
  Pose pose = upwash::dds::testing::make_sample<Pose>(1);
  pose.id = a.id;
  for (std::uint64_t k = 0; Clock::now() < give_up; ++k) {
    pose.tick = k;
    writer.write(pose);
    std::this_thread::sleep_for(std::chrono::milliseconds{a.period_ms});
  }
  return 1;  // should have been killed
}

// Exits only when no other process can still need this one: every process
// first announces its AircraftInfo, then re-announces it with leader_id
// "saw-all" once it has seen all N. When all N say "saw-all", every process
// has this one's info; the last announcement is then flushed (acknowledged by
// every reader still matched, i.e. every process not yet gone) before exit.
int run_formation(const Arguments& a) {
  Participant participant(ParticipantOptions{.domain_id = a.domain, .name = "peer/" + a.id, .qos = qos_of(a)});
  Writer<AircraftInfo> writer(participant);
  Reader<AircraftInfo> reader(participant);
  AircraftInfo me = upwash::dds::testing::make_sample<AircraftInfo>(3);
  me.id = a.id;
  me.leader_id = "";
  writer.write(me);
  std::set<std::string> seen;
  std::set<std::string> saw_all;
  const auto give_up = Clock::now() + std::chrono::seconds{a.timeout_s};
  bool announced = false;
  while (static_cast<int>(saw_all.size()) < a.expect && Clock::now() < give_up) {
    reader.wait(20ms);
    for (const AircraftInfo& info : reader.take()) {
      seen.insert(info.id);
      if (info.leader_id == "saw-all") saw_all.insert(info.id);
    }
    if (!announced && static_cast<int>(seen.size()) >= a.expect) {
      me.leader_id = "saw-all";
      writer.write(me);
      announced = true;
    }
  }
  const bool flushed = writer.wait_for_acknowledgments(std::chrono::seconds{5});
  if (static_cast<int>(saw_all.size()) < a.expect || !flushed) {
    std::fprintf(stderr, "peer %s: saw %zu of %d aircraft, %zu saw all; %d readers matched; flushed %d\n", a.id.c_str(),
                 seen.size(), a.expect, saw_all.size(), writer.status().matched_readers, flushed);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments a = parse(argc, argv);
    if (a.mode == "echo") return run_echo(a);
    if (a.mode == "publish-pose") return run_publish_pose(a);
    if (a.mode == "formation") return run_formation(a);
    std::fprintf(stderr, "upwash_dds_peer: unknown mode %s\n", a.mode.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "upwash_dds_peer: %s\n", e.what());
  }
  return 2;
}
