// Which vendor profile the processes of a run get: the one place that decides it, for
// upwash-launch and for the DDS bench (tests/bench/dds), so that both run the same DDS setup.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace upwash::launch {

/// Sets the vendor's profile variable (dds::vendor_profile_variable()) that every child
/// inherits. `profile`: "" keeps the environment's variable if set, else the shipped
/// loopback-only profile `data_folder/dds/<vendor>-loopback.xml` (DDS-NOTES: default discovery
/// multicasts on every interface); "none" unsets it (vendor defaults); anything else is the
/// path of the user's profile. Throws program::MissingData when the shipped profile is missing.
/// The other vendor's variable, when unset, gets its shipped loopback profile too (when the data
/// folder has it), so that a process of the other vendor's build in a mixed run never falls back
/// to the vendor defaults (docs/DDS-NOTES.md: Fast DDS's default transports abort next to Cyclone).
void select_dds_profile(const std::string& profile, const std::filesystem::path& data_folder);

/// Why the Cyclone DDS configuration `uri` (a CYCLONEDDS_URI value: XML fragments and files, plain
/// paths or file:// URIs, comma-separated, a later one overriding an earlier one) may let its
/// participants announce multicast locators; "" when its last General/AllowMulticast is false or
/// spdp (multicast for participant discovery at most: every announced locator is unicast), or
/// when it sets none (upwash's Cyclone backend then applies its default, spdp). A
/// formation with Fast DDS 2.9.1 processes needs that of every Cyclone participant that matches
/// them: Fast DDS aborts when readers of several Cyclone participants share a multicast locator
/// (docs/DDS-NOTES.md, "Foreign participants").
std::string cyclone_multicast_problem(std::string_view uri);

/// For a run whose processes come from both vendors' builds, after select_dds_profile(profile,
/// ...): "" when the DDS setup its processes inherit keeps every Cyclone participant free of
/// multicast locators (the shipped loopback profile does), else why upwash-launch refuses it
/// (`--profile none`, or a Cyclone configuration that allows multicast data). `--profile none` is
/// refused as measured (2 of 2 mixed runs aborted) before the Cyclone backend defaulted to spdp;
/// not measured since.
std::string mixed_vendor_refusal(const std::string& profile);

/// The network of a deployment as one host sees it.
struct HostNetwork {
  std::string address;              ///< this host's IPv4 address: the only interface DDS uses
  std::vector<std::string> peers;   ///< every host's address (this one's too): unicast discovery
};

/// Writes both vendors' profiles for one host of a deployment into `dir`
/// (cyclonedds-hosts.xml, fastdds-hosts.xml) and sets both vendors' variables to them, so that
/// a process of either vendor uses only `network.address`, discovers its peers by unicast to
/// their addresses (no multicast, no discovery server: the peer-list form works for both vendors
/// and mixed runs), and repairs a lost sample within milliseconds (docs/PROTOCOL.md, "Several
/// hosts"). Returns the two files.
std::vector<std::filesystem::path> select_hosts_profiles(const HostNetwork& network, const std::filesystem::path& dir);

}  // namespace upwash::launch
