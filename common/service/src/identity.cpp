// A process's identity in its participant's user data.
#include "upwash/service/identity.hpp"

#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <map>
#include <sstream>

#include "upwash/dds/messages.hpp"
#include "upwash/program/version.hpp"

namespace upwash::service {
namespace {

/// Marks our user data (and its own format's version, independent of the wire protocol).
constexpr std::string_view kMagic = "upwash/1";

}  // namespace

Identity own_identity(std::string_view run_id, const config::Scenario& scenario) {
  const program::BuildInfo& b = program::build_info();
  return {std::string(run_id),      scenario_digest(scenario),
          dds::protocol::version,   std::string(b.dds_vendor),
          std::string(b.dds_version), std::string(b.git_revision),
          static_cast<std::int64_t>(::getpid())};
}

std::string scenario_digest(const config::Scenario& scenario) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  for (const unsigned char c : config::to_yaml(scenario)) {
    h ^= c;
    h *= 1099511628211ull;  // FNV prime
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, h);
  return text;
}

std::string encode(const Identity& id) {
  return std::string(kMagic) + " run=" + id.run_id + " scenario=" + id.scenario_digest +
         " protocol=" + std::to_string(id.protocol) + " vendor=" + id.vendor + " version=" + id.vendor_version +
         " git=" + id.git_revision + " pid=" + std::to_string(id.pid);
}

std::optional<Identity> parse_identity(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::string word;
  if (!(in >> word) || word != kMagic) return std::nullopt;
  std::map<std::string, std::string> fields;
  while (in >> word) {
    const auto eq = word.find('=');
    if (eq == std::string::npos) return std::nullopt;
    fields[word.substr(0, eq)] = word.substr(eq + 1);
  }
  Identity id;
  try {
    id.run_id = fields.at("run");
    id.scenario_digest = fields.at("scenario");
    id.protocol = std::stoi(fields.at("protocol"));
    id.vendor = fields.at("vendor");
    id.vendor_version = fields.at("version");
    id.git_revision = fields.at("git");
    id.pid = std::stoll(fields.at("pid"));
  } catch (const std::exception&) {  // a field missing or not a number: not ours after all
    return std::nullopt;
  }
  return id;
}

std::string conflict(const Identity& mine, const Identity& theirs) {
  if (theirs.run_id != mine.run_id) return "";
  if (theirs.protocol != mine.protocol)
    return "protocol " + std::to_string(theirs.protocol) + " against this process's " + std::to_string(mine.protocol);
  if (theirs.scenario_digest != mine.scenario_digest)
    return "scenario digest " + theirs.scenario_digest + " against this process's " + mine.scenario_digest +
           " (started with another scenario file or other settings)";
  return "";
}

}  // namespace upwash::service
