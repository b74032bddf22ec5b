// Every message type survives a trip between two participants, in one process
// and across two processes, field for field.
#include <gtest/gtest.h>

#include "child_process.hpp"
#include "support.hpp"

namespace upwash::dds::testing {
namespace {

constexpr int kRounds = 3;  // seed 0 carries strings of the full wire length

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

TEST(RoundTrip, EveryTypeBetweenTwoParticipantsInOneProcess) {
  const std::int32_t domain = test_domain(11);
  Participant sender(options(domain, "test/sender"));
  Participant receiver(options(domain, "test/receiver"));
  auto lanes = lanes_for_every_type(sender, receiver);
  const std::vector<std::string> problems = exchange_every_type(lanes, kRounds);
  EXPECT_TRUE(problems.empty()) << join(problems);
}

TEST(RoundTrip, EveryTypeThroughAnotherProcessAndBack) {
  const std::int32_t domain = test_domain(12);
  Participant participant(options(domain, "test/roundtrip"));
  // Out on "ping" to the peer, which writes each sample back on "pong".
  auto lanes = lanes_for_every_type(participant, participant, {.partition = "ping"}, {.partition = "pong"});
  ChildProcess peer(peer_program(), {"echo", "--domain", std::to_string(domain), "--count",
                                     std::to_string(kRounds * static_cast<int>(lanes.size()))});
  const std::vector<std::string> problems = exchange_every_type(lanes, kRounds);
  EXPECT_TRUE(problems.empty()) << join(problems);
  EXPECT_EQ(peer.wait_for_exit(10s), 0) << "the echo peer saw other samples than were sent";
}

TEST(RoundTrip, StringsLongerThanTheirWireBoundAreRefused) {
  Participant participant(options(test_domain(11), "test/bounds"));
  Writer<Pose> poses(participant);
  Pose pose = make_sample<Pose>(1);
  pose.id = std::string(kMaxAircraftIdLength + 1, 'u');
  EXPECT_THROW(poses.write(pose), Error);
  pose.id = std::string(kMaxAircraftIdLength, 'u');
  EXPECT_NO_THROW(poses.write(pose));

  Writer<Progress> progress(participant);
  EXPECT_THROW(progress.write({std::string(kMaxParticipantNameLength + 1, 'p'), 1, ""}), Error);
  EXPECT_THROW(progress.write({"esc/f", 1, std::string(kMaxWaitReasonLength + 1, 'w')}), Error);
  Writer<AircraftInfo> infos(participant);
  AircraftInfo info = make_sample<AircraftInfo>(1);
  info.leader_id = std::string(kMaxAircraftIdLength + 1, 'l');
  EXPECT_THROW(infos.write(info), Error);
}

TEST(RoundTrip, BadParticipantOptionsAreRefused) {
  EXPECT_THROW(Participant(options(-1, "test/bad")), Error);
  EXPECT_THROW(Participant(options(kMaxDomainId + 1, "test/bad")), Error);
  EXPECT_THROW(Participant(options(test_domain(11), "test/bad", {.deadline = -1ms})), Error);
}

}  // namespace
}  // namespace upwash::dds::testing
