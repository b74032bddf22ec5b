// A DDS domain participant: the process's membership of one DDS domain.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "upwash/dds/qos.hpp"

namespace upwash::dds {

namespace detail {
class ParticipantCore;  // defined by the vendor backend
}

/// Highest DDS domain id both vendors accept with their default port mapping.
inline constexpr std::int32_t kMaxDomainId = 232;

/// How to join a domain.
struct ParticipantOptions {
  std::int32_t domain_id = 0;   ///< 0 .. kMaxDomainId; each test and each run uses its own
  std::string name = "upwash";  ///< shown by discovery tools, e.g. "uav/uav2"
  QosOptions qos{};             ///< deadline and liveliness for every endpoint of this participant
  /// The run this participant belongs to ("" = none). Every endpoint's partition is then put
  /// inside the run's (run_partition()), so that two runs on one domain never see each other's
  /// samples; processes of one run must all be given the same id.
  std::string run_id{};
  /// Announced to every other participant in discovery (their peers() shows it): the services put
  /// their identity here (service::Identity). At most kMaxUserData bytes.
  std::string user_data{};
};

/// Most bytes of ParticipantOptions::user_data (both vendors carry far more; this keeps the
/// discovery packet small).
inline constexpr std::size_t kMaxUserData = 512;

/// Another participant of the domain, as its discovery announced it.
struct PeerParticipant {
  std::string name;       ///< its ParticipantOptions::name
  std::string user_data;  ///< its ParticipantOptions::user_data
};

/// The partition an endpoint of run `run_id` uses for `partition` ("" = the default one):
/// "upwash.run.RUN" and "upwash.run.RUN.PARTITION" (wildcards in PARTITION keep working); just
/// `partition` when `run_id` is "".
std::string run_partition(std::string_view run_id, std::string_view partition);

/// Membership of one DDS domain. Writers, readers and wait sets are created
/// on a participant and keep its vendor entity alive, so they may outlive the
/// Participant object itself.
///
/// A vendor XML profile given by the user is honoured: Fast DDS reads the file
/// named by FASTRTPS_DEFAULT_PROFILES_FILE, Cyclone DDS the configuration in
/// CYCLONEDDS_URI (deploy/dds/ ships loopback-only ones). A profile that does
/// not load is an Error, not a silent fallback to the vendor's defaults. Our
/// topic QoS (src/qos.cpp) is applied on top of the profile's defaults.
class Participant {
 public:
  /// Joins the domain; throws Error when the vendor refuses (bad profile, bad domain id).
  explicit Participant(const ParticipantOptions& options);
  /// Leaves the domain once the last endpoint created on it is gone.
  ~Participant();
  Participant(Participant&&) noexcept;
  Participant& operator=(Participant&&) noexcept;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The DDS domain id.
  [[nodiscard]] std::int32_t domain_id() const noexcept;
  /// The participant's name.
  [[nodiscard]] const std::string& name() const noexcept;
  /// The deployment-wide QoS choices endpoints of this participant use.
  [[nodiscard]] const QosOptions& qos_options() const noexcept;

  /// The other participants of the domain that are alive now, as discovery knows them (this one
  /// excluded; a participant of another run is listed too: runs share the domain, not data).
  [[nodiscard]] std::vector<PeerParticipant> peers() const;

  /// The backend's participant (for Writer, Reader and WaitSet only).
  [[nodiscard]] const std::shared_ptr<detail::ParticipantCore>& core() const noexcept { return core_; }

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
};

/// The vendor this library was built against: "fastdds" or "cyclonedds".
std::string_view vendor_name() noexcept;

/// How a user's XML profile is named to one vendor: the environment variable and its value for a
/// file (known for both vendors, whichever this library was built against, so that a launcher can
/// configure the processes of a mixed-vendor run).
struct VendorProfile {
  std::string_view vendor;    ///< "fastdds" or "cyclonedds"
  std::string_view variable;  ///< "FASTRTPS_DEFAULT_PROFILES_FILE" or "CYCLONEDDS_URI"
  std::string_view prefix;    ///< before the file's path: "" or "file://" (Cyclone wants a URI)
  /// The value naming the XML file at `path`.
  [[nodiscard]] std::string value(std::string_view path) const { return std::string(prefix) + std::string(path); }
};

/// Both vendors' profile naming.
const std::vector<VendorProfile>& vendor_profiles();

/// The environment variable naming the user's vendor profile:
/// "FASTRTPS_DEFAULT_PROFILES_FILE" or "CYCLONEDDS_URI".
std::string_view vendor_profile_variable() noexcept;

/// The value to put into vendor_profile_variable() to use the XML file at
/// `path` (Cyclone wants a file:// URI, Fast DDS a plain path).
std::string vendor_profile_value(std::string_view path);

}  // namespace upwash::dds
