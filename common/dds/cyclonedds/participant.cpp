// Cyclone DDS backend: Participant, and the domain it lives in.
#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <map>
#include <mutex>
#include <string>

#include "core.hpp"
#include "internal.hpp"
#include "wire.hpp"

namespace upwash::dds::detail {
namespace {

// Our defaults, applied before the user's configuration (which overrides
// them): unicast discovery (a loopback-only profile, no multicast) reaches
// peers through the well-known ports of participant indices 0 ..
// MaxAutoParticipantIndex, whose default of 9 allows only about 10 processes
// per host and domain. 119 keeps every port below the next domain's range
// (7400 + 250 d + 11 + 2 * 119 < 7400 + 250 (d + 1)).
// AllowMulticast spdp: multicast for discovery only, so that our readers announce unicast
// locators only; Fast DDS 2.9.1 aborts when two or more matching readers share a multicast data
// locator (docs/DDS-NOTES.md, "Foreign participants": 3 of 3 with multicast data, 0 of 3 with spdp).
constexpr const char* kDefaultConfig =
    "<CycloneDDS><Domain id=\"any\"><General><AllowMulticast>spdp</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>"
    "</Discovery></Domain></CycloneDDS>";

// A Cyclone domain is created explicitly (so that our defaults apply) by the
// first participant on it in this process and deleted with the last one.
struct DomainUse {
  dds_entity_t handle = 0;  // 0: someone else created the domain
  int participants = 0;
};

std::mutex& domains_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::map<std::int32_t, DomainUse>& domains() {
  static std::map<std::int32_t, DomainUse> uses;
  return uses;
}

void acquire_domain(std::int32_t domain_id) {
  std::lock_guard lock(domains_mutex());
  DomainUse& use = domains()[domain_id];
  if (use.participants++ > 0) return;
  std::string config = kDefaultConfig;
  const char* user = std::getenv(std::string(vendor_profile_variable()).c_str());
  if (user != nullptr && *user != '\0') config.append(",").append(user);
  const dds_entity_t domain = dds_create_domain(static_cast<dds_domainid_t>(domain_id), config.c_str());
  if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) {  // PRECONDITION_NOT_MET: exists already
    domains().erase(domain_id);
    throw Error("Cyclone DDS refused to create domain " + std::to_string(domain_id) + ": " + reason(domain) +
                " (a configuration that does not load, or no free participant index: see"
                " Discovery/MaxAutoParticipantIndex)" +
                (user != nullptr && *user != '\0' ? std::string("; configuration ") + std::string(vendor_profile_variable()) + "=" + user
                                                  : std::string()));
  }
  use.handle = domain > 0 ? domain : 0;
}

void release_domain(std::int32_t domain_id) {
  std::lock_guard lock(domains_mutex());
  auto it = domains().find(domain_id);
  if (it == domains().end() || --it->second.participants > 0) return;
  if (it->second.handle > 0) dds_delete(it->second.handle);
  domains().erase(it);
}

dds_entity_t create_participant(const ParticipantOptions& options) {
  validate(options);
  acquire_domain(options.domain_id);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, options.name.c_str());
  if (!options.user_data.empty()) dds_qset_userdata(qos, options.user_data.data(), options.user_data.size());
  const dds_entity_t participant = dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), qos, nullptr);
  dds_delete_qos(qos);
  if (participant < 0) {
    release_domain(options.domain_id);
    throw Error("Cyclone DDS refused to create participant \"" + options.name + "\" on domain " +
                std::to_string(options.domain_id) + ": " + reason(participant));
  }
  return participant;
}

}  // namespace

std::string reason(dds_return_t code) { return dds_strretcode(code); }

const dds_topic_descriptor_t& topic_descriptor(Topic topic) {
  switch (topic) {
#define UPWASH_CYCLONEDDS_DESCRIPTOR_CASE(Msg) \
  case Topic::Msg:                             \
    return Wire<Msg>::descriptor();
    UPWASH_DDS_FOR_EACH_MESSAGE(UPWASH_CYCLONEDDS_DESCRIPTOR_CASE)
#undef UPWASH_CYCLONEDDS_DESCRIPTOR_CASE
  }
  return Wire<AircraftInfo>::descriptor();  // not reached: the switch covers every Topic
}

ParticipantCore::ParticipantCore(const ParticipantOptions& options_in)
    : options(options_in), participant_(create_participant(options_in)) {
  const dds_entity_t reader = dds_create_reader(participant(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr);
  if (reader < 0) throw Error("Cyclone DDS refused a reader of the DCPSParticipant built-in topic: " + reason(reader));
  peer_reader_ = Entity(reader);
}

std::vector<PeerParticipant> ParticipantCore::peers() const {
  constexpr std::size_t kMax = 512;  // far more participants than a domain of ours holds
  std::vector<void*> samples(kMax, nullptr);
  std::vector<dds_sample_info_t> infos(kMax);
  dds_guid_t self{};
  dds_get_guid(participant(), &self);
  const dds_return_t n = dds_read(peer_reader_.get(), samples.data(), infos.data(), kMax, kMax);
  if (n < 0) throw Error("reading the DCPSParticipant built-in topic: " + reason(n));
  std::vector<PeerParticipant> out;
  for (dds_return_t i = 0; i < n; ++i) {
    const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[static_cast<std::size_t>(i)]);
    const dds_sample_info_t& info = infos[static_cast<std::size_t>(i)];
    if (!info.valid_data || info.instance_state != DDS_IST_ALIVE) continue;
    if (std::equal(std::begin(p->key.v), std::end(p->key.v), std::begin(self.v))) continue;
    PeerParticipant peer;
    char* name = nullptr;
    if (dds_qget_entity_name(p->qos, &name) && name != nullptr) peer.name = name;
    dds_free(name);
    void* data = nullptr;
    std::size_t size = 0;
    if (dds_qget_userdata(p->qos, &data, &size) && data != nullptr) peer.user_data.assign(static_cast<char*>(data), size);
    dds_free(data);
    out.push_back(std::move(peer));
  }
  if (n > 0) dds_return_loan(peer_reader_.get(), samples.data(), n);
  return out;
}

ParticipantCore::~ParticipantCore() {
  peer_reader_.reset();
  participant_.reset();  // deletes the topics too
  release_domain(options.domain_id);
}

dds_entity_t ParticipantCore::topic(Topic which) {
  std::lock_guard lock(mutex_);
  dds_entity_t& entry = topics_[static_cast<std::size_t>(which)];
  if (entry > 0) return entry;
  const std::string name(topic_name(which));
  const dds_entity_t created =
      dds_create_topic(participant(), &topic_descriptor(which), name.c_str(), nullptr, nullptr);
  if (created < 0) throw Error(describe("creating the topic", which, reason(created)));
  entry = created;
  return entry;
}

}  // namespace upwash::dds::detail

namespace upwash::dds {

std::string_view vendor_name() noexcept { return "cyclonedds"; }

}  // namespace upwash::dds
