#include "profile.hpp"

#include "upwash/dds/participant.hpp"
#include "upwash/program/paths.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <stdexcept>

namespace upwash::launch {
namespace {

/// The shipped loopback profile of `vendor` in the data folder.
std::filesystem::path shipped_profile(const std::filesystem::path& data_folder, std::string_view vendor) {
  return data_folder / "dds" / (std::string(vendor) + "-loopback.xml");
}

// Reliability across hosts. A lockstep tick waits for every sample of the tick, so a lost sample
// stalls the run until the writer's next heartbeat makes the reader ask for it again: Fast DDS
// sends one every 3 s by default and answers a NACK after 5 ms, Cyclone every 100 ms. Both are
// set here to a heartbeat every kHeartbeatMs while a writer has samples not yet acknowledged
// (an idle writer sends none in Cyclone; Fast DDS sends them regardless, at a cost of one small
// datagram per writer and period) and an immediate answer, so a loss is repaired within a few
// milliseconds. Measured: docs/PROTOCOL.md, "Several hosts".
constexpr int kHeartbeatMs = 5;

// AllowMulticast false also keeps the Fast DDS processes of a mixed run alive: Fast DDS 2.9.1
// aborts when several Cyclone readers of its topics share a multicast locator (cyclone_multicast_problem).
std::string cyclone_hosts_xml(const HostNetwork& n) {
  std::string peers;
  for (const std::string& p : n.peers) peers += "        <Peer address=\"" + p + "\"/>\n";
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!-- upwash-launch --deployment: this host's share of a run across hosts (services/launch/profile.cpp) -->\n"
         "<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
         "  <Domain id=\"any\">\n"
         "    <General>\n"
         "      <Interfaces>\n"
         "        <NetworkInterface address=\"" + n.address + "\"/>\n"
         "      </Interfaces>\n"
         "      <AllowMulticast>false</AllowMulticast>\n"
         "    </General>\n"
         "    <Discovery>\n"
         "      <ParticipantIndex>auto</ParticipantIndex>\n"
         "      <MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>\n"
         "      <Peers>\n" + peers +
         "      </Peers>\n"
         "    </Discovery>\n"
         "    <Internal>\n"
         "      <HeartbeatInterval min=\"" + std::to_string(kHeartbeatMs) + "ms\" minsched=\"" +
         std::to_string(kHeartbeatMs) + "ms\">" + std::to_string(kHeartbeatMs) + "ms</HeartbeatInterval>\n"
         "      <NackDelay>0ms</NackDelay>\n"
         "      <AckDelay>1ms</AckDelay>\n"
         "    </Internal>\n"
         "  </Domain>\n"
         "</CycloneDDS>\n";
}

std::string fastdds_locator(const std::string& address) {
  return "            <locator><udpv4><address>" + address + "</address></udpv4></locator>\n";
}

std::string fastdds_hosts_xml(const HostNetwork& n) {
  std::string peers;
  for (const std::string& p : n.peers) peers += fastdds_locator(p);
  const std::string heartbeat_ns = std::to_string(kHeartbeatMs * 1000000);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!-- upwash-launch --deployment: this host's share of a run across hosts (services/launch/profile.cpp) -->\n"
         "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">\n"
         "  <profiles>\n"
         "    <transport_descriptors>\n"
         "      <transport_descriptor>\n"
         "        <transport_id>upwash_udp_hosts</transport_id>\n"
         "        <type>UDPv4</type>\n"
         "        <interfaceWhiteList><address>" + n.address + "</address></interfaceWhiteList>\n"
         "        <maxInitialPeersRange>120</maxInitialPeersRange>\n"
         "      </transport_descriptor>\n"
         "    </transport_descriptors>\n"
         "    <participant profile_name=\"upwash_hosts\" is_default_profile=\"true\">\n"
         "      <rtps>\n"
         "        <useBuiltinTransports>false</useBuiltinTransports>\n"
         "        <userTransports><transport_id>upwash_udp_hosts</transport_id></userTransports>\n"
         "        <builtin>\n"
         "          <metatrafficUnicastLocatorList>\n" + fastdds_locator(n.address) +
         "          </metatrafficUnicastLocatorList>\n"
         "          <initialPeersList>\n" + peers +
         "          </initialPeersList>\n"
         "        </builtin>\n"
         "      </rtps>\n"
         "    </participant>\n"
         "    <data_writer profile_name=\"upwash_writer\" is_default_profile=\"true\">\n"
         "      <times>\n"
         "        <heartbeatPeriod><sec>0</sec><nanosec>" + heartbeat_ns + "</nanosec></heartbeatPeriod>\n"
         "        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>\n"
         "      </times>\n"
         "    </data_writer>\n"
         "    <data_reader profile_name=\"upwash_reader\" is_default_profile=\"true\">\n"
         "      <times>\n"
         "        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>\n"
         "      </times>\n"
         "    </data_reader>\n"
         "  </profiles>\n"
         "</dds>\n";
}

/// The texts of a CYCLONEDDS_URI value in Cyclone's order (ddsi_config.c, 0.10): an item that
/// starts with '<' is XML up to its end (it may hold commas; taken here up to a comma right after a
/// '>'), any other one the path of a file, "file://" optional, up to the next comma.
std::optional<std::vector<std::string>> cyclone_config_texts(std::string_view uri, std::string& unreadable) {
  std::vector<std::string> texts;
  std::size_t i = 0;
  auto skip = [&] {
    while (i < uri.size() && (std::isspace(static_cast<unsigned char>(uri[i])) != 0 || uri[i] == ',')) ++i;
  };
  for (skip(); i < uri.size(); skip()) {
    std::size_t end = i;
    if (uri[i] == '<') {
      end = uri.size();
      for (std::size_t gt = uri.find('>', i); gt != std::string_view::npos; gt = uri.find('>', gt + 1)) {
        std::size_t j = gt + 1;
        while (j < uri.size() && std::isspace(static_cast<unsigned char>(uri[j])) != 0) ++j;
        if (j == uri.size() || uri[j] == ',') {
          end = j;
          break;
        }
      }
      texts.emplace_back(uri.substr(i, end - i));
    } else {
      end = std::min(uri.find(',', i), uri.size());
      std::string path(uri.substr(i, end - i));
      while (!path.empty() && std::isspace(static_cast<unsigned char>(path.back())) != 0) path.pop_back();
      std::ifstream in(path);
      if (!in && path.rfind("file://", 0) == 0) in.open(path.substr(7));
      if (!in) {
        unreadable = path;
        return std::nullopt;
      }
      texts.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    i = end;
  }
  return texts;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

void select_dds_profile(const std::string& profile, const std::filesystem::path& data_folder) {
  const std::string variable(dds::vendor_profile_variable());
  if (profile == "none") {
    unsetenv(variable.c_str());
  } else if (!profile.empty()) {
    setenv(variable.c_str(), dds::vendor_profile_value(std::filesystem::absolute(profile).string()).c_str(), 1);
  } else if (std::getenv(variable.c_str()) == nullptr) {
    const std::filesystem::path shipped = shipped_profile(data_folder, dds::vendor_name());
    if (!std::filesystem::exists(shipped))
      throw program::MissingData("the shipped DDS profile " + shipped.string() + " is missing");
    setenv(variable.c_str(), dds::vendor_profile_value(shipped.string()).c_str(), 1);
  }
  if (profile == "none") return;
  for (const dds::VendorProfile& other : dds::vendor_profiles()) {
    if (other.vendor == dds::vendor_name()) continue;
    const std::string other_variable(other.variable);
    const std::filesystem::path shipped = shipped_profile(data_folder, other.vendor);
    if (std::getenv(other_variable.c_str()) == nullptr && std::filesystem::exists(shipped))
      setenv(other_variable.c_str(), other.value(shipped.string()).c_str(), 1);
  }
}

std::string cyclone_multicast_problem(std::string_view uri) {
  std::string unreadable;
  const std::optional<std::vector<std::string>> texts = cyclone_config_texts(uri, unreadable);
  if (!texts) return "cannot read its file " + unreadable;
  // Element names are case-insensitive in Cyclone's configuration; an inline fragment may close
  // an element with "</>".
  static const std::regex element(R"(<\s*AllowMulticast\s*>([^<]*)<\s*/\s*(AllowMulticast\s*)?>)", std::regex::icase);
  std::optional<std::string> value;
  for (const std::string& text : *texts)
    for (auto it = std::sregex_iterator(text.begin(), text.end(), element); it != std::sregex_iterator(); ++it)
      value = (*it)[1].str();
  if (!value) return "";  // upwash's Cyclone backend defaults to spdp (common/dds/cyclonedds/participant.cpp)
  // A set of words: false, spdp, asm, ssm, true, or default.
  std::string words;
  for (char c : *value) words += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::size_t start = 0;
  while (start <= words.size()) {
    const std::size_t comma = std::min(words.find(',', start), words.size());
    std::string word = words.substr(start, comma - start);
    word.erase(0, word.find_first_not_of(" \t\r\n"));
    word.erase(word.find_last_not_of(" \t\r\n") + 1);
    if (word != "false" && word != "spdp") return "it sets General/AllowMulticast to '" + *value + "'";
    start = comma + 1;
  }
  return "";
}

std::string mixed_vendor_refusal(const std::string& profile) {
  const std::string why =
      ": Fast DDS 2.9.1 processes abort (OutputTrafficManager assertion) when readers of several Cyclone DDS "
      "participants announce a multicast locator (docs/DDS-NOTES.md, \"Foreign participants\"); use the shipped "
      "profiles (no --profile) or a Cyclone DDS configuration with General/AllowMulticast false";
  if (profile == "none") return "--profile none (the vendors' defaults) cannot run processes of both DDS vendors" + why;
  for (const dds::VendorProfile& v : dds::vendor_profiles()) {
    if (v.vendor != "cyclonedds") continue;
    const std::string variable(v.variable);
    const char* value = std::getenv(variable.c_str());
    if (value == nullptr || *value == '\0') continue;  // the backend's default: spdp
    const std::string problem = cyclone_multicast_problem(value);
    if (!problem.empty()) return variable + "=" + value + ": " + problem + why;
  }
  return "";
}

std::vector<std::filesystem::path> select_hosts_profiles(const HostNetwork& network, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> files;
  for (const dds::VendorProfile& v : dds::vendor_profiles()) {
    const std::filesystem::path file = std::filesystem::absolute(dir / (std::string(v.vendor) + "-hosts.xml"));
    write_text(file, v.vendor == "cyclonedds" ? cyclone_hosts_xml(network) : fastdds_hosts_xml(network));
    setenv(std::string(v.variable).c_str(), v.value(file.string()).c_str(), 1);
    files.push_back(file);
  }
  return files;
}

}  // namespace upwash::launch
