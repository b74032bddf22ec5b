#include "upwash/sim/run_folder.hpp"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string_view>
#include <utility>

namespace upwash::sim {

namespace {

// The per-tick CSVs: name and header (the column list, docs/PROTOCOL.md step 7).
constexpr const char* kPosesCsv = "poses.csv";
constexpr const char* kPosesHeader = "tick,t,id,x,y,z,yaw";
constexpr const char* kSamplesCsv = "drag_samples.csv";
constexpr const char* kSamplesHeader = "tick,t,id,rel_x,rel_y,rel_z,cost,delta_cd_true,delta_cl";
constexpr const char* kCommandsCsv = "esc_commands.csv";
constexpr const char* kCommandsHeader = "tick,id,rel_y,rel_z";
constexpr const char* kStatesCsv = "esc_state.csv";
constexpr const char* kStatesHeader = "tick,id,centre_y,centre_z,g1,g2,h11,h22,p11,p22,p33,p44";
constexpr const char* kRepliesCsv = "drag_replies.csv";
constexpr const char* kRepliesHeader = "tick,follower_id,request_id,delta_cl,delta_cd,status,shard";
constexpr const char* kAircraftHeader = "id,role,leader_id,span_m,area_m2,speed_mps,alpha_rad,lift_coefficient,oswald";

/// A file's rows are handed to the operating system by themselves once they reach this size.
constexpr std::size_t kRowsHandedOutAt = 64 * 1024;

[[noreturn]] void fail_io(const std::filesystem::path& path, const char* what, int error) {
  throw RunFolderError(path.string() + ": " + what + " failed: " + std::strerror(error));
}

/// Writes all of `text` to `fd`; false (errno set) when a write fails or writes nothing.
bool write_all(const FileCalls& calls, int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = calls.write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

/// Appends one printf-formatted row to `out`.
void add_row_v(std::string& out, const char* format, va_list args) {
  char row[512];
  const int n = std::vsnprintf(row, sizeof row, format, args);
  if (n < 0 || static_cast<std::size_t>(n) >= sizeof row) throw std::logic_error("run folder: a row over 512 bytes");
  out.append(row, static_cast<std::size_t>(n));
}
__attribute__((format(printf, 2, 3))) void add_row(std::string& out, const char* format, ...) {
  va_list args;
  va_start(args, format);
  add_row_v(out, format, args);
  va_end(args);
}

}  // namespace

/// One CSV of the folder: its rows not yet handed out, and how much of it is whole rows on disk.
struct RunFolderWriter::File {
  File(std::filesystem::path file, const char* header, const WriterOptions& options)
      : path(std::move(file)), calls(options.calls) {
    const int flags = O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (options.append ? 0 : O_TRUNC);
    fd = ::open(path.c_str(), flags, 0644);
    if (fd < 0) throw std::runtime_error(path.string() + ": cannot be written: " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
      const int error = errno;
      ::close(fd);
      fail_io(path, "stat", error);
    }
    size = st.st_size;
    if (size == 0) {
      rows = std::string(header) + "\n";
      hand_out();
    }
  }
  ~File() {
    if (fd >= 0) ::close(fd);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  /// One write(2) of every pending row. On failure the file is cut back to its whole rows.
  void hand_out() {
    if (failed) throw RunFolderError(path.string() + ": not written after an earlier failure");
    if (rows.empty()) return;
    if (!write_all(calls, fd, rows)) fail("write");
    size += static_cast<off_t>(rows.size());
    rows.clear();
  }
  void sync() {
    hand_out();
    if (calls.fsync(fd) != 0) fail("fsync");
  }
  void close() {
    sync();
    ::close(fd);
    fd = -1;
  }
  [[noreturn]] void fail(const char* what) {
    const int error = errno;
    failed = true;
    rows.clear();
    if (::ftruncate(fd, size) == 0) (void)::fsync(fd);  // whole rows only; best effort on a failing disk
    fail_io(path, what, error);
  }
  /// Appends one printf-formatted row; hands the rows out once they reach kRowsHandedOutAt.
  __attribute__((format(printf, 2, 3))) void add(const char* format, ...) {
    if (failed) throw RunFolderError(path.string() + ": not written after an earlier failure");
    va_list args;
    va_start(args, format);
    add_row_v(rows, format, args);
    va_end(args);
    if (rows.size() >= kRowsHandedOutAt) hand_out();
  }

  std::filesystem::path path;
  FileCalls calls;
  int fd = -1;
  std::string rows;  ///< formatted, not yet handed to the operating system
  off_t size = 0;    ///< bytes of whole rows in the file
  bool failed = false;
};

RunFolderWriter::RunFolderWriter(const std::filesystem::path& dir, const config::Scenario& scenario, RunKind kind,
                                 const WriterOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot be created: " + ec.message());
  replace_file(dir / "scenario.yaml", config::to_yaml(scenario), options.calls);
  poses_ = std::make_unique<File>(dir / kPosesCsv, kPosesHeader, options);
  samples_ = std::make_unique<File>(dir / kSamplesCsv, kSamplesHeader, options);
  commands_ = std::make_unique<File>(dir / kCommandsCsv, kCommandsHeader, options);
  states_ = std::make_unique<File>(dir / kStatesCsv, kStatesHeader, options);
  if (kind == RunKind::Distributed) replies_ = std::make_unique<File>(dir / kRepliesCsv, kRepliesHeader, options);
}

RunFolderWriter::~RunFolderWriter() = default;

void RunFolderWriter::on_pose(const PoseRecord& r) {
  poses_->add("%llu,%.17g,%s,%.17g,%.17g,%.17g,%.17g\n", static_cast<unsigned long long>(r.tick), r.t_s, r.id.c_str(),
              r.position_m.x(), r.position_m.y(), r.position_m.z(), r.yaw_rad);
}

void RunFolderWriter::on_sample(const SampleRecord& r) {
  samples_->add("%llu,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", static_cast<unsigned long long>(r.tick), r.t_s,
                r.id.c_str(), r.relative_m.x(), r.relative_m.y(), r.relative_m.z(), r.cost, r.delta_cd_true,
                r.delta_cl);
}

void RunFolderWriter::on_command(const CommandRecord& r) {
  commands_->add("%llu,%s,%.17g,%.17g\n", static_cast<unsigned long long>(r.tick), r.id.c_str(), r.command_m.x(),
                 r.command_m.y());
}

void RunFolderWriter::on_esc_state(const EscStateRecord& r) {
  const esc::Estimate& e = r.estimate;
  states_->add("%llu,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
               static_cast<unsigned long long>(r.tick), r.id.c_str(), e.centre_m.x(), e.centre_m.y(), e.state[0],
               e.state[1], e.state[2], e.state[3], e.covariance[0], e.covariance[1], e.covariance[2], e.covariance[3]);
}

void RunFolderWriter::on_reply(const ReplyRecord& r) {
  if (!replies_) throw std::logic_error("RunFolderWriter::on_reply: an in-process run folder has no drag replies");
  replies_->add("%llu,%s,%llu,%.17g,%.17g,%d,%d\n", static_cast<unsigned long long>(r.tick), r.follower_id.c_str(),
                static_cast<unsigned long long>(r.request_id), r.delta_cl, r.delta_cd, r.status, r.shard);
}

void RunFolderWriter::write_out() {
  for (File* f : {poses_.get(), samples_.get(), commands_.get(), states_.get(), replies_.get()})
    if (f) f->hand_out();
}

void RunFolderWriter::sync() {
  for (File* f : {poses_.get(), samples_.get(), commands_.get(), states_.get(), replies_.get()})
    if (f) f->sync();
}

void RunFolderWriter::close() {
  for (File* f : {poses_.get(), samples_.get(), commands_.get(), states_.get(), replies_.get()})
    if (f && f->fd >= 0) f->close();
}

void replace_file(const std::filesystem::path& file, const std::string& text, const FileCalls& calls) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunFolderError(file.string() + ": cannot be written: " + std::strerror(errno));
  const auto fail = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    fail_io(file, what, error);
  };
  if (!write_all(calls, fd, text)) fail("write");
  if (calls.fsync(fd) != 0) fail("fsync");
  if (::close(fd) != 0) fail_io(file, "close", errno);
  if (::rename(tmp.c_str(), file.c_str()) != 0) fail_io(file, "rename", errno);
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0) fail_io(dir, "open", errno);
  const int synced = calls.fsync(dir_fd);
  const int error = errno;
  ::close(dir_fd);
  if (synced != 0) fail_io(dir, "fsync", error);
}

void write_aircraft(const std::filesystem::path& dir, const std::vector<AircraftRecord>& aircraft) {
  std::string text = std::string(kAircraftHeader) + "\n";
  for (const AircraftRecord& a : aircraft) {
    const aero::AircraftParams& p = a.aircraft;
    add_row(text, "%s,%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", a.id.c_str(), a.leader ? "leader" : "follower",
            a.leader_id.c_str(), p.span_m, p.area_m2, p.speed_mps, p.alpha_rad, p.lift_coefficient, p.oswald);
  }
  replace_file(dir / "aircraft.csv", text);
}

void write_summary(const std::filesystem::path& dir, const std::string& vendor,
                   const std::vector<ProcessRecord>& processes, const config::Scenario& sc, const RunResult& result) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["vendor"] = vendor;
  j["ticks"] = result.ticks;
  j["dt_s"] = sc.dt_s;
  j["processes"] = nlohmann::json::array();
  for (const ProcessRecord& p : processes) {
    nlohmann::json row{{"name", p.name}, {"pid", p.pid}};
    if (p.exit_code) row["exit_code"] = *p.exit_code;
    if (!p.vendor.empty()) {
      row["vendor"] = p.vendor;
      row["vendor_version"] = p.vendor_version;
      row["git_revision"] = p.git_revision;
    }
    j["processes"].push_back(row);
  }
  const double b = sc.span_m();
  j["followers"] = nlohmann::json::object();
  for (const FollowerResult& f : result.followers) {
    const ConvergenceMetrics& m = f.metrics;
    j["followers"][f.id] = {
        {"converged", m.converged},
        {"t_converge_s", m.t_converge_s},
        {"final_offset_b", {f.final_offset_b.x(), f.final_offset_b.y(), f.final_offset_b.z()}},
        {"drag_reduction_pct", f.drag_reduction_pct},
        {"optimum_b", {f.optimum.y_m / b, f.optimum.z_m / b}},
        {"optimum_reduction_pct", f.optimum.reduction_pct},
        {"final_error_b", m.final_error_b},
        {"overshoot_b", m.overshoot_b},
        {"max_step_b", m.max_step_b},
        {"total_variation_b", m.total_variation_b},
        {"fitness_j", f.fitness_j},
    };
  }
  const ClosestApproach& c = result.closest;
  j["closest_approach"] = {
      {"distance_m", std::isfinite(c.distance_m) ? nlohmann::json(c.distance_m) : nlohmann::json()},
      {"tick", c.tick},
      {"between", {c.first, c.second}}};
  replace_file(dir / "summary.json", j.dump(2) + "\n");
}

std::string summary_table(const config::Scenario& sc, const RunResult& result) {
  std::ostringstream o;
  char line[256];
  std::snprintf(line, sizeof line, "%-12s %-9s %9s %22s %17s %10s %10s\n", "follower", "converged", "t_conv[s]",
                "final (x,y,z) [b]", "optimum (y,z) [b]", "saved [%]", "best [%]");
  o << line;
  const double b = sc.span_m();
  for (const FollowerResult& f : result.followers) {
    std::snprintf(line, sizeof line, "%-12s %-9s %9.2f   (%5.2f, %5.3f, %5.3f)    (%6.3f, %5.3f) %10.1f %10.1f\n",
                  f.id.c_str(), f.metrics.converged ? "yes" : "no", f.metrics.t_converge_s, f.final_offset_b.x(),
                  f.final_offset_b.y(), f.final_offset_b.z(), f.optimum.y_m / b, f.optimum.z_m / b,
                  f.drag_reduction_pct, f.optimum.reduction_pct);
    o << line;
  }
  return o.str();
}

// ---- recovery -------------------------------------------------------------------------------------

namespace {

using Fields = std::vector<std::string_view>;

bool parse(std::string_view s, std::uint64_t& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}
bool parse(std::string_view s, int& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}
/// Exact: from_chars gives the double nearest the text, which for %.17g output is the double written.
bool parse(std::string_view s, double& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty() && std::isfinite(out);
}
bool parse(std::string_view s, std::string& out) {
  out.assign(s);
  return !s.empty();
}
template <class... Out>
bool parse_all(const Fields& f, Out&... out) {
  std::size_t i = 0;
  return (parse(f[i++], out) && ...);
}

bool parse_row(const Fields& f, PoseRecord& r) {
  return parse_all(f, r.tick, r.t_s, r.id, r.position_m.x(), r.position_m.y(), r.position_m.z(), r.yaw_rad);
}
bool parse_row(const Fields& f, SampleRecord& r) {
  return parse_all(f, r.tick, r.t_s, r.id, r.relative_m.x(), r.relative_m.y(), r.relative_m.z(), r.cost,
                   r.delta_cd_true, r.delta_cl);
}
bool parse_row(const Fields& f, CommandRecord& r) {
  return parse_all(f, r.tick, r.id, r.command_m.x(), r.command_m.y()) && r.tick >= 1;  // commands start at tick 1
}
bool parse_row(const Fields& f, EscStateRecord& r) {
  esc::Estimate& e = r.estimate;
  return parse_all(f, r.tick, r.id, e.centre_m.x(), e.centre_m.y(), e.state[0], e.state[1], e.state[2], e.state[3],
                   e.covariance[0], e.covariance[1], e.covariance[2], e.covariance[3]);
}
bool parse_row(const Fields& f, ReplyRecord& r) {
  return parse_all(f, r.tick, r.follower_id, r.request_id, r.delta_cl, r.delta_cd, r.status, r.shard);
}

/// The tick whose rows a record belongs with, and the aircraft it is of.
std::uint64_t slot_of(const CommandRecord& r) { return r.tick - 1; }  // issued at the tick before
template <class Record>
std::uint64_t slot_of(const Record& r) {
  return r.tick;
}
const std::string& id_of(const ReplyRecord& r) { return r.follower_id; }
template <class Record>
const std::string& id_of(const Record& r) {
  return r.id;
}

/// The whole rows of one per-tick CSV, in order.
template <class Record>
struct Table {
  std::filesystem::path path;
  const char* header = nullptr;
  std::size_t header_end = 0;  ///< bytes of the header line; 0: no whole header (the file starts again)
  std::vector<Record> rows;
  std::vector<std::size_t> ends;  ///< per row, the byte offset just after it
  std::vector<std::uint64_t> slots;
};

/// Reads `name`: its header, then rows while each is whole (newline-terminated: a kill inside a
/// write(2) leaves whole rows and at most one partial line without its newline), parses, names an
/// aircraft of its kind (`followers_only`) and comes after the row before it (tick, member order).
template <class Record>
Table<Record> read_table(const std::filesystem::path& dir, const char* name, const char* header,
                         const config::Scenario& sc, bool followers_only) {
  Table<Record> t;
  t.path = dir / name;
  t.header = header;
  std::ifstream in(t.path, std::ios::binary);
  if (!in) {
    if (std::filesystem::exists(t.path)) fail_io(t.path, "open", errno);
    return t;
  }
  const std::string text(std::istreambuf_iterator<char>(in), {});
  if (in.bad()) fail_io(t.path, "read", errno);
  const std::string_view all(text);
  const std::size_t header_nl = all.find('\n');
  if (header_nl == std::string_view::npos || all.substr(0, header_nl) != header) return t;
  t.header_end = header_nl + 1;
  const std::size_t columns = static_cast<std::size_t>(std::count(header, header + std::strlen(header), ',')) + 1;
  const std::size_t first_member = followers_only ? sc.leaders.size() : 0;
  std::uint64_t last_slot = 0;
  int last_member = -1;
  Fields fields;
  for (std::size_t pos = t.header_end; pos < all.size();) {
    const std::size_t nl = all.find('\n', pos);
    if (nl == std::string_view::npos) break;  // torn: no newline
    const std::string_view line = all.substr(pos, nl - pos);
    fields.clear();
    for (std::size_t from = 0;;) {
      const std::size_t comma = line.find(',', from);
      fields.push_back(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from));
      if (comma == std::string_view::npos) break;
      from = comma + 1;
    }
    Record r;
    if (fields.size() != columns || !parse_row(fields, r)) break;
    const int member = sc.find_member(id_of(r));
    if (member < static_cast<int>(first_member)) break;  // unknown, or a leader in a follower's file
    const std::uint64_t slot = slot_of(r);
    const bool after = t.rows.empty() || slot > last_slot || (slot == last_slot && member > last_member);
    if (!after) break;
    last_slot = slot;
    last_member = member;
    t.rows.push_back(std::move(r));
    t.slots.push_back(slot);
    t.ends.push_back(nl + 1);
    pos = nl + 1;
  }
  return t;
}

/// The leading ticks the table holds whole: lockstep, every one of `per_tick` aircraft's rows;
/// wall clock (ticks may lack rows), every tick up to its last one.
template <class Record>
std::uint64_t whole_ticks(const Table<Record>& t, std::size_t per_tick, bool lockstep) {
  if (per_tick == 0) return std::numeric_limits<std::uint64_t>::max();  // no such aircraft: no limit
  if (!lockstep) return t.rows.empty() ? 0 : t.slots.back() + 1;
  std::uint64_t d = 0;
  // Rows are strictly ordered by (tick, member), so n rows starting and ending at tick d are all of it.
  while ((d + 1) * per_tick <= t.rows.size() && t.slots[d * per_tick] == d && t.slots[(d + 1) * per_tick - 1] == d) ++d;
  return d;
}

/// Cuts the table's file to its header and the rows of ticks < `ticks` (a file without a whole
/// header is written again with just its header); returns those rows.
template <class Record>
std::vector<Record> cut_to(Table<Record>& t, std::uint64_t ticks) {
  const auto keep = static_cast<std::size_t>(std::lower_bound(t.slots.begin(), t.slots.end(), ticks) - t.slots.begin());
  if (t.header_end == 0)
    replace_file(t.path, std::string(t.header) + "\n");
  else if (::truncate(t.path.c_str(), static_cast<off_t>(keep ? t.ends[keep - 1] : t.header_end)) != 0)
    fail_io(t.path, "truncate", errno);
  t.rows.resize(keep);
  return std::move(t.rows);
}

}  // namespace

RecoveredRun recover_run_folder(const std::filesystem::path& dir, const config::Scenario& sc) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunFolderError(dir.string() + ": cannot be created: " + ec.message());
  const std::filesystem::path scenario_file = dir / "scenario.yaml";
  if (std::ifstream in{scenario_file, std::ios::binary}) {
    const std::string text(std::istreambuf_iterator<char>(in), {});
    if (text != config::to_yaml(sc))
      throw RunFolderError(scenario_file.string() + ": is another scenario's run; --resume needs the same --scenario");
  }
  auto poses = read_table<PoseRecord>(dir, kPosesCsv, kPosesHeader, sc, false);
  auto samples = read_table<SampleRecord>(dir, kSamplesCsv, kSamplesHeader, sc, true);
  auto commands = read_table<CommandRecord>(dir, kCommandsCsv, kCommandsHeader, sc, true);
  auto states = read_table<EscStateRecord>(dir, kStatesCsv, kStatesHeader, sc, true);
  auto replies = read_table<ReplyRecord>(dir, kRepliesCsv, kRepliesHeader, sc, true);
  const bool lockstep = sc.clock == config::ClockMode::Lockstep;
  const std::size_t members = sc.members(), followers = sc.followers.size();
  const std::uint64_t ticks =
      std::min({sc.ticks(), whole_ticks(poses, members, lockstep), whole_ticks(samples, followers, lockstep),
                whole_ticks(commands, followers, lockstep), whole_ticks(states, followers, lockstep),
                whole_ticks(replies, followers, lockstep)});
  return {ticks,
          cut_to(poses, ticks),
          cut_to(samples, ticks),
          cut_to(commands, ticks),
          cut_to(states, ticks),
          cut_to(replies, ticks)};
}

void replay_run(const RecoveredRun& run, const config::Scenario& sc, RunTally& tally) {
  const std::size_t followers = sc.followers.size();
  std::vector<aero::AircraftPose> poses(sc.members());
  std::vector<const SampleRecord*> samples(followers);
  std::vector<const CommandRecord*> commands(followers);
  std::vector<const EscStateRecord*> states(followers);
  std::size_t next_pose = 0, next_sample = 0, next_command = 0, next_state = 0;
  // Points at rows[next ..] of tick `tick` by follower (rows are in tick order, then member order).
  const auto gather = [&](const auto& rows, std::size_t& next, std::uint64_t tick, auto& by_follower) {
    std::fill(by_follower.begin(), by_follower.end(), nullptr);
    for (; next < rows.size() && rows[next].tick == tick; ++next)
      by_follower[static_cast<std::size_t>(sc.find_member(id_of(rows[next]))) - sc.leaders.size()] = &rows[next];
  };
  for (std::uint64_t k = 0; k < run.ticks; ++k) {
    std::size_t poses_held = 0;
    for (; next_pose < run.poses.size() && run.poses[next_pose].tick == k; ++next_pose, ++poses_held) {
      const PoseRecord& r = run.poses[next_pose];
      poses[static_cast<std::size_t>(sc.find_member(r.id))] = {r.position_m, r.yaw_rad};
    }
    if (poses_held == poses.size()) tally.add_poses(k, poses);
    gather(run.samples, next_sample, k, samples);
    gather(run.commands, next_command, k + 1, commands);  // issued at tick k
    gather(run.states, next_state, k, states);
    for (std::size_t i = 0; i < followers; ++i)
      if (samples[i] && commands[i] && states[i])
        tally.add(i, k, samples[i]->relative_m, samples[i]->delta_cd_true, commands[i]->command_m,
                  states[i]->estimate.covariance);
  }
}

}  // namespace upwash::sim
