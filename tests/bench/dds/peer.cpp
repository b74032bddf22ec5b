// upwash-dds-bench-peer: the other processes of upwash-dds-bench (not for direct use).
//
//   echo   --domain D
//       The raw ping-pong server: answers every DragRequest with a DragReply
//       (zeros, same follower_id/tick/request_id) on the asker's reply
//       partition. Same types, topics, QoS and partitions as upwash-wake, no
//       physics and no waiting for poses.
//   sink   --domain D
//       Stands in for the recorder's DragReply reader (every reply partition),
//       which upwash-wake waits for before it answers: takes and drops.
//   client --domain D --ask ID[,ID...] [--scenario FILE --pose ID[,ID...]]
//       Plays followers: for each follower in --ask, tick after tick, publishes
//       the Pose(k) of the aircraft it owns (--pose; AircraftInfo once), sends
//       DragRequest(k) and waits for the DragReply on the follower's reply
//       partition (resending after --resend-ms), then goes on to tick k+1.
//       Posed aircraft that do not ask (the leader) publish Pose(k) when the
//       first asking follower of this process starts tick k. As in a run, each
//       aircraft has a Pose writer of its own and each follower a DragRequest
//       writer of its own (upwash-wake counts them before it answers). Talks to
//       the bench on stdin/stdout (peer_protocol.hpp).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "peer_protocol.hpp"
#include "process.hpp"
#include "timing.hpp"
#include "upwash/aero/formation_wake.hpp"
#include "upwash/config/scenario.hpp"
#include "upwash/dds/dds.hpp"
#include "upwash/flight/leader_path.hpp"
#include "upwash/service/names.hpp"
#include "upwash/sim/factory.hpp"

namespace {

using namespace std::chrono_literals;
using namespace upwash;
using namespace upwash::dds;
using bench::monotonic_now_ns;

/// Where every aircraft of a scenario is at tick k: the leader on its path, each
/// follower held at its start offset in the leader's body frame.
class PoseBook {
 public:
  explicit PoseBook(const config::Scenario& scenario)
      : scenario_(scenario), path_(sim::make_leader_path(scenario.leaders.front())) {}

  [[nodiscard]] bool knows(const std::string& id) const { return id == scenario_.leaders.front().id || follower(id); }

  [[nodiscard]] Pose pose(const std::string& id, std::uint64_t tick) const {
    const double t_s = static_cast<double>(tick) * scenario_.dt_s;
    aero::AircraftPose p = path_->pose_at(t_s);
    if (const config::FollowerSpec* f = follower(id))
      p.position_m = aero::body_to_world(p, scenario_.leaders.front().aircraft.alpha_rad, f->start_m);
    const double speed_mps = scenario_.leaders.front().aircraft.speed_mps;
    return {.id = id,
            .tick = tick,
            .t_s = t_s,
            .x_m = p.position_m.x(),
            .y_m = p.position_m.y(),
            .z_m = p.position_m.z(),
            .yaw_rad = p.yaw_rad,
            .vx_mps = speed_mps * std::cos(p.yaw_rad),
            .vy_mps = speed_mps * std::sin(p.yaw_rad),
            .vz_mps = 0.0};
  }

  [[nodiscard]] AircraftInfo info(const std::string& id) const {
    const config::FollowerSpec* f = follower(id);
    const aero::AircraftParams& a = f ? f->aircraft : scenario_.leaders.front().aircraft;
    return {.id = id,
            .role = f ? AircraftRole::follower : AircraftRole::leader,
            .leader_id = f ? scenario_.leaders.front().id : "",
            .span_m = a.span_m,
            .area_m2 = a.area_m2,
            .speed_mps = a.speed_mps,
            .alpha_rad = a.alpha_rad,
            .lift_coefficient = a.lift_coefficient,
            .oswald = a.oswald};
  }

 private:
  [[nodiscard]] const config::FollowerSpec* follower(const std::string& id) const {
    for (const config::FollowerSpec& f : scenario_.followers)
      if (f.id == id) return &f;
    return nullptr;
  }
  config::Scenario scenario_;
  std::unique_ptr<flight::LeaderPath> path_;
};

/// What the bench said on stdin ("go FROM UNTIL MAX"), read by a thread of its own.
struct GoSignal {
  std::atomic<bool> go{false};
  std::atomic<bool> stdin_closed{false};
  std::atomic<std::int64_t> from_ns{0};
  std::atomic<std::int64_t> until_ns{0};
  std::atomic<std::uint64_t> max_samples{0};

  void listen() {
    std::thread([this] {
      std::string line;
      while (std::getline(std::cin, line)) {
        std::istringstream words(line);
        std::string word;
        std::int64_t from = 0, until = 0;
        std::uint64_t max = 0;
        if (words >> word >> from >> until >> max && word == bench::protocol::kGo) {
          from_ns = from;
          until_ns = until;
          max_samples = max;
          go = true;
        }
      }
      stdin_closed = true;
    }).detach();
  }
};

/// One aircraft whose Pose this client publishes, with its own writer (as its upwash-uav would).
struct PosedAircraft {
  PosedAircraft(const Participant& participant, std::string aircraft_id)
      : id(std::move(aircraft_id)), writer(participant, EndpointOptions{service::aircraft_partition(id)}) {}
  std::string id;
  Writer<Pose> writer;
};

/// One follower this client plays.
struct Asker {
  Asker(const Participant& participant, std::string follower_id, Writer<Pose>* pose_writer)
      : id(std::move(follower_id)),
        own_pose(pose_writer),
        requests(participant),
        replies(participant, {.partition = reply_partition(id)}) {}
  std::string id;
  Writer<Pose>* own_pose;  ///< null when another process (or nobody) publishes its Pose
  Writer<DragRequest> requests;
  Reader<DragReply> replies;
  DragRequest pending;
  std::uint64_t next_request_id = 1;
  std::int64_t tick_start_ns = 0;  ///< before this tick's poses were written
  std::int64_t request_ns = 0;     ///< first send of `pending`
  std::int64_t last_send_ns = 0;
  bool answered_once = false;
};

/// What a client measured.
struct ClientRecord {
  std::vector<std::int64_t> rtt_ns;          ///< first write of the tick (Pose(k), else the request) -> reply taken
  std::vector<std::int64_t> request_rtt_ns;  ///< DragRequest(k) written -> reply taken
  std::uint64_t replies_in_window = 0;
  std::uint64_t replies_total = 0;
  std::uint64_t resends = 0;
  std::uint64_t stale_replies = 0;  ///< replies to a request already answered (after a resend)
  std::uint64_t bad_status = 0;     ///< replies whose status is an error
};

std::vector<std::string> split_ids(const std::string& text) {
  std::vector<std::string> ids;
  std::stringstream in(text);
  for (std::string id; std::getline(in, id, ',');)
    if (!id.empty()) ids.push_back(id);
  return ids;
}

bool inside_private_netns() {
  const char* flag = std::getenv("UPWASH_NETNS");
  return flag != nullptr && std::string(flag) == "1";
}

struct ClientArgs {
  int domain = -1;
  std::string ask;
  std::string pose;
  std::string scenario;
  std::string name = "bench/client";
  int resend_ms = 200;
  int timeout_s = 300;
};

int run_client(const ClientArgs& args) {
  const std::vector<std::string> ask_ids = split_ids(args.ask);
  const std::vector<std::string> pose_ids = split_ids(args.pose);
  std::optional<PoseBook> book;
  if (!args.scenario.empty()) book.emplace(config::load_scenario(args.scenario));
  for (const std::string& id : pose_ids)
    if (!book || !book->knows(id)) throw std::runtime_error("--pose " + id + ": not an aircraft of --scenario");
  const auto asks = [&](const std::string& id) {
    return std::find(ask_ids.begin(), ask_ids.end(), id) != ask_ids.end();
  };

  Participant participant({.domain_id = args.domain, .name = args.name});
  std::optional<Writer<AircraftInfo>> infos;
  std::deque<PosedAircraft> posed;
  std::vector<PosedAircraft*> idle;  // posed here, asking nobody (the leader)
  for (const std::string& id : pose_ids) {
    if (!infos) infos.emplace(participant);
    infos->write(book->info(id));
    posed.emplace_back(participant, id);
    if (!asks(id)) idle.push_back(&posed.back());
  }
  std::deque<Asker> askers;
  WaitSet waitset(participant);
  for (const std::string& id : ask_ids) {
    Writer<Pose>* own = nullptr;
    for (PosedAircraft& p : posed)
      if (p.id == id) own = &p.writer;
    waitset.attach(askers.emplace_back(participant, id, own).replies);
  }

  const std::int64_t give_up_ns = monotonic_now_ns() + bench::s_to_ns(args.timeout_s);
  const std::chrono::seconds match_timeout{args.timeout_s};
  const bool matched = std::all_of(askers.begin(), askers.end(),
                                   [&](const Asker& a) { return a.requests.wait_for_matched(1, match_timeout); }) &&
                       std::all_of(posed.begin(), posed.end(),
                                   [&](const PosedAircraft& p) { return p.writer.wait_for_matched(1, match_timeout); });
  if (!matched) {
    std::fprintf(stderr, "%s: no server matched\n", args.name.c_str());
    return 1;
  }

  GoSignal signal;
  signal.listen();
  ClientRecord record;
  std::optional<std::uint64_t> shared_posed_tick;
  const std::int64_t resend_ns = std::int64_t{args.resend_ms} * 1'000'000;

  const auto begin_tick = [&](Asker& a, std::uint64_t tick) {
    a.tick_start_ns = monotonic_now_ns();
    if (!shared_posed_tick || tick > *shared_posed_tick) {
      for (PosedAircraft* p : idle) p->writer.write(book->pose(p->id, tick));
      shared_posed_tick = tick;
    }
    const Pose own = book ? book->pose(a.id, tick) : Pose{.id = a.id, .tick = tick};
    if (a.own_pose) a.own_pose->write(own);
    a.pending = {.follower_id = a.id,
                 .tick = tick,
                 .request_id = a.next_request_id++,
                 .x_m = own.x_m,
                 .y_m = own.y_m,
                 .z_m = own.z_m,
                 .yaw_rad = own.yaw_rad};
    a.request_ns = a.last_send_ns = monotonic_now_ns();
    a.requests.write(a.pending);
  };
  const auto on_reply = [&](Asker& a, std::int64_t now_ns) {
    ++record.replies_total;
    a.answered_once = true;
    if (signal.go) {
      const std::int64_t from = signal.from_ns, until = signal.until_ns;
      const std::uint64_t max = signal.max_samples;
      if (a.request_ns >= from && a.request_ns < until && (max == 0 || record.rtt_ns.size() < max)) {
        record.rtt_ns.push_back(now_ns - a.tick_start_ns);
        record.request_rtt_ns.push_back(now_ns - a.request_ns);
      }
      if (now_ns >= from && now_ns < until) ++record.replies_in_window;
    }
    begin_tick(a, a.pending.tick + 1);
  };

  for (Asker& a : askers) begin_tick(a, 0);
  bool ready = false;
  std::vector<DragReply> got;
  while (true) {
    const std::int64_t now_ns = monotonic_now_ns();
    if (bench::stop_requested() || (signal.stdin_closed && !signal.go)) return 0;
    if (now_ns > give_up_ns) {
      std::fprintf(stderr, "%s: gave up after %d s\n", args.name.c_str(), args.timeout_s);
      return 1;
    }
    if (signal.go &&
        (now_ns >= signal.until_ns || (signal.max_samples != 0 && record.rtt_ns.size() >= signal.max_samples)))
      break;
    if (!ready && std::all_of(askers.begin(), askers.end(), [](const Asker& a) { return a.answered_once; })) {
      std::printf("%s\n", std::string(bench::protocol::kReady).c_str());
      std::fflush(stdout);
      ready = true;
    }
    // Sleep until a reply, the next resend, the end of the window, or 50 ms (to notice "go").
    std::int64_t wake_ns = now_ns + 50'000'000;
    if (signal.go) wake_ns = std::min<std::int64_t>(wake_ns, signal.until_ns);
    for (const Asker& a : askers) wake_ns = std::min(wake_ns, a.last_send_ns + resend_ns);
    waitset.wait(std::chrono::nanoseconds{std::max<std::int64_t>(wake_ns - now_ns, 0)});
    for (Asker& a : askers) {
      got.clear();
      a.replies.take(got);
      for (const DragReply& reply : got) {
        if (reply.request_id != a.pending.request_id) {
          ++record.stale_replies;
          continue;
        }
        if (reply.status != drag_status::ok && reply.status != drag_status::no_aircraft_ahead) ++record.bad_status;
        on_reply(a, monotonic_now_ns());
      }
    }
    const std::int64_t after_ns = monotonic_now_ns();
    for (Asker& a : askers) {
      if (after_ns - a.last_send_ns < resend_ns) continue;
      a.requests.write(a.pending);
      a.last_send_ns = after_ns;
      ++record.resends;
    }
  }

  const nlohmann::json result = {{"askers", askers.size()},
                                 {"stopped_ns", monotonic_now_ns()},
                                 {"rtt_ns", record.rtt_ns},
                                 {"request_rtt_ns", record.request_rtt_ns},
                                 {"replies_in_window", record.replies_in_window},
                                 {"replies_total", record.replies_total},
                                 {"resends", record.resends},
                                 {"stale_replies", record.stale_replies},
                                 {"bad_status", record.bad_status}};
  std::printf("%s %s\n", std::string(bench::protocol::kResult).c_str(), result.dump().c_str());
  std::fflush(stdout);
  return 0;
}

int run_echo(int domain) {
  Participant participant({.domain_id = domain, .name = "bench/echo"});
  Reader<DragRequest> requests(participant);
  std::map<std::string, std::unique_ptr<Writer<DragReply>>, std::less<>> writers;
  std::vector<DragRequest> got;
  while (!bench::stop_requested()) {
    if (!requests.wait(100ms)) continue;
    got.clear();
    requests.take(got);
    for (const DragRequest& r : got) {
      auto it = writers.find(r.follower_id);
      if (it == writers.end()) {
        auto writer = std::make_unique<Writer<DragReply>>(participant, EndpointOptions{reply_partition(r.follower_id)});
        writer->wait_for_matched(1, 2s);  // the first reply would go nowhere; the client resends anyway
        it = writers.emplace(r.follower_id, std::move(writer)).first;
      }
      it->second->write({.follower_id = r.follower_id, .tick = r.tick, .request_id = r.request_id});
    }
  }
  return 0;
}

int run_sink(int domain) {
  Participant participant({.domain_id = domain, .name = "bench/reply-sink"});
  Reader<DragReply> replies(participant, {.partition = std::string(kAllReplyPartitions)});
  std::vector<DragReply> got;
  while (!bench::stop_requested()) {
    if (!replies.wait(100ms)) continue;
    got.clear();
    replies.take(got);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"upwash-dds-bench-peer: the echo server and the follower clients of upwash-dds-bench"};
  app.require_subcommand(1);
  int echo_domain = -1;
  CLI::App* echo = app.add_subcommand("echo", "answer DragRequest with DragReply (raw ping-pong server)");
  echo->add_option("--domain", echo_domain, "DDS domain id")->required()->check(CLI::Range(0, kMaxDomainId));
  int sink_domain = -1;
  CLI::App* sink = app.add_subcommand("sink", "take and drop every DragReply (the recorder's reader, for upwash-wake)");
  sink->add_option("--domain", sink_domain, "DDS domain id")->required()->check(CLI::Range(0, kMaxDomainId));
  ClientArgs client_args;
  CLI::App* client = app.add_subcommand("client", "play followers asking for drag (stdin/stdout: peer_protocol.hpp)");
  client->add_option("--domain", client_args.domain, "DDS domain id")->required()->check(CLI::Range(0, kMaxDomainId));
  client->add_option("--ask", client_args.ask, "followers that ask, comma-separated")->required();
  client->add_option("--pose", client_args.pose, "aircraft whose AircraftInfo and Pose(k) this process publishes");
  client->add_option("--scenario", client_args.scenario, "scenario file (needed with --pose)")
      ->check(CLI::ExistingFile);
  client->add_option("--name", client_args.name, "participant name");
  client->add_option("--resend-ms", client_args.resend_ms, "resend an unanswered request after this long")
      ->check(CLI::PositiveNumber);
  client->add_option("--timeout-s", client_args.timeout_s, "give up after this long")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!inside_private_netns()) {
    std::fprintf(stderr, "upwash-dds-bench-peer: refusing to run outside tests/netns-run (UPWASH_NETNS is not 1)\n");
    return 2;
  }
  bench::install_stop_handlers();
  try {
    if (*echo) return run_echo(echo_domain);
    if (*sink) return run_sink(sink_domain);
    return run_client(client_args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "upwash-dds-bench-peer: %s\n", e.what());
    return 1;
  }
}
