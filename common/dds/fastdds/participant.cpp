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

constexpr const char* kProfileVariable = "FASTRTPS_DEFAULT_PROFILES_FILE";

// Loads the user's profile, if any, so that a file that does not parse is an
// Error instead of a silent fallback to the defaults (Fast DDS only logs it),
// then returns the default participant QoS the profiles define.
fdds::DomainParticipantQos default_participant_qos() {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (const char* path = std::getenv(kProfileVariable); path != nullptr && *path != '\0') {
    if (factory->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
      throw Error(std::string("Fast DDS profile ") + path + " (from " + kProfileVariable +
                  ") does not load; see the Fast DDS log above");
    }
  }
  factory->load_profiles();  // once per process; makes the profile's default participant QoS the default
  return factory->get_default_participant_qos();
}

fdds::DomainParticipant* create_participant(const ParticipantOptions& options) {
  validate(options);
  fdds::DomainParticipantQos qos = default_participant_qos();
  qos.name(options.name);
  auto* participant = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(options.domain_id), qos);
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
    : options(options_in), participant(create_participant(options_in)) {}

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

std::string_view vendor_profile_variable() noexcept { return detail::kProfileVariable; }

std::string vendor_profile_value(std::string_view path) { return std::string(path); }

}  // namespace upwash::dds
