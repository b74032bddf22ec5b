// What every program prints for --version: the project's version, the DDS vendor it was built
// with and that vendor's version, and the git revision it was built from (all captured when
// CMake configured the build; "unknown" where there was none to capture).
#pragma once

#include <string>
#include <string_view>

namespace upwash::program {

/// The facts --version reports.
struct BuildInfo {
  std::string_view project_version;  ///< e.g. "0.1.0" (project() in CMakeLists.txt)
  std::string_view dds_vendor;       ///< "fastdds", "cyclonedds", or "none" (built without DDS)
  std::string_view dds_version;      ///< the vendor's version as its CMake package reported it
  std::string_view git_revision;     ///< commit hash, or "unknown" (not built from a git checkout)
};

/// This build's facts.
const BuildInfo& build_info() noexcept;

/// The --version text of `program` (e.g. "upwash-uav"), three lines without a trailing newline:
///
///     upwash-uav 0.1.0
///     DDS vendor: fastdds 2.9.1
///     git revision: b91ae0e1f2a3
std::string version_text(std::string_view program);

}  // namespace upwash::program
