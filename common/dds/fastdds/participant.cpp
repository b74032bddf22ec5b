// Fast DDS backend: Participant.
#include <cstdlib>
#include <string>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "core.hpp"
#include "internal.hpp"
#include "wire.hpp"

namespace upwash::dds::detail {
namespace {

// Loads the user's profile, if any, so that a file that does not parse is an
// Error instead of a silent fallback to the defaults (Fast DDS only logs it),
// then returns the default participant QoS the profiles define.
fdds::DomainParticipantQos default_participant_qos() {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (const char* path = std::getenv(std::string(vendor_profile_variable()).c_str()); path != nullptr && *path != '\0') {
    if (factory->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
      throw Error(std::string("Fast DDS profile ") + path + " (from " + std::string(vendor_profile_variable()) +
                  ") does not load; see the Fast DDS log above");
    }
  }
  factory->load_profiles();  // once per process; makes the profile's default participant QoS the default
  return factory->get_default_participant_qos();
}

fdds::DomainParticipant* create_participant(const ParticipantOptions& options,
                                            fdds::DomainParticipantListener* listener) {
  validate(options);
  fdds::DomainParticipantQos qos = default_participant_qos();
  qos.name(options.name);
  qos.user_data().data_vec().assign(options.user_data.begin(), options.user_data.end());
  // StatusMask::none(): the listener hears discovery only, never a reader's or writer's status
  // (those stay with the endpoints' own listeners).
  auto* participant = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(options.domain_id), qos, listener, fdds::StatusMask::none());
  if (participant == nullptr) {
    throw Error("Fast DDS refused to create participant \"" + options.name + "\" on domain " +
                std::to_string(options.domain_id));
  }
  return participant;
}

}  // namespace

fdds::TopicDataType* make_type_support(Topic topic) {
  switch (topic) {
#define UPWASH_FASTDDS_TYPE_CASE(Msg) \
  case Topic::Msg:                    \
    return new Wire<Msg>::support();
    UPWASH_DDS_FOR_EACH_MESSAGE(UPWASH_FASTDDS_TYPE_CASE)
#undef UPWASH_FASTDDS_TYPE_CASE
  }
  return nullptr;
}

ParticipantCore::ParticipantCore(const ParticipantOptions& options_in)
    : options(options_in), participant(create_participant(options_in, &listener_)) {}

void ParticipantCore::PeerListener::on_participant_discovery(fdds::DomainParticipant*,
                                                             fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  std::lock_guard lock(mutex_);
  switch (info.status) {
    case Status::DISCOVERED_PARTICIPANT:
    case Status::CHANGED_QOS_PARTICIPANT: {
      const auto& data = info.info.m_userData.data_vec();
      peers_[info.info.m_guid] = {info.info.m_participantName.to_string(), std::string(data.begin(), data.end())};
      break;
    }
    case Status::REMOVED_PARTICIPANT:
    case Status::DROPPED_PARTICIPANT:
      peers_.erase(info.info.m_guid);
      break;
  }
}

std::vector<PeerParticipant> ParticipantCore::PeerListener::peers() const {
  std::lock_guard lock(mutex_);
  std::vector<PeerParticipant> out;
  for (const auto& [guid, peer] : peers_) out.push_back(peer);
  return out;
}

std::vector<PeerParticipant> ParticipantCore::peers() const { return listener_.peers(); }

ParticipantCore::~ParticipantCore() {
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

fdds::Topic* ParticipantCore::topic(Topic which) {
  std::lock_guard lock(mutex_);
  fdds::Topic*& entry = topics_[static_cast<std::size_t>(which)];
  if (entry != nullptr) return entry;
  fdds::TypeSupport type(make_type_support(which));
  if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
    throw Error(describe("registering type " + std::string(type_name(which)), which, "Fast DDS refused"));
  }
  entry = participant->create_topic(std::string(topic_name(which)), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (entry == nullptr) throw Error(describe("creating the topic", which, "Fast DDS refused"));
  return entry;
}

}  // namespace upwash::dds::detail

namespace upwash::dds {

std::string_view vendor_name() noexcept { return "fastdds"; }

}  // namespace upwash::dds
