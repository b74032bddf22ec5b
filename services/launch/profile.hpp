// Which vendor profile the processes of a run get: the one place that decides it, for
// upwash-launch and for the DDS bench (tests/bench/dds), so that both run the same DDS setup.
#pragma once

#include <filesystem>
#include <string>

namespace upwash::launch {

/// Sets the vendor's profile variable (dds::vendor_profile_variable()) that every child
/// inherits. `profile`: "" keeps the environment's variable if set, else the shipped
/// loopback-only profile `data_folder/dds/<vendor>-loopback.xml` (DDS-NOTES: default discovery
/// multicasts on every interface); "none" unsets it (vendor defaults); anything else is the
/// path of the user's profile. Throws program::MissingData when the shipped profile is missing.
void select_dds_profile(const std::string& profile, const std::filesystem::path& data_folder);

}  // namespace upwash::launch
