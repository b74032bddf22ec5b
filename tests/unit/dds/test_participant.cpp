// A participant announces its user data in discovery, and sees the other participants' own.
#include <gtest/gtest.h>

#include <algorithm>

#include "support.hpp"

namespace upwash::dds::testing {
namespace {

/// The peers of `p` once `count` of them are known (or what is known after the discovery timeout).
std::vector<PeerParticipant> peers_once(const Participant& p, std::size_t count) {
  const auto until = std::chrono::steady_clock::now() + kDiscoveryTimeout;
  std::vector<PeerParticipant> peers = p.peers();
  while (peers.size() < count && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(10ms);
    peers = p.peers();
  }
  return peers;
}

TEST(Participant, PeersShowWhatEachAnnouncesAndNeverThemselves) {
  const std::int32_t domain = test_domain(24);
  ParticipantOptions a_options = options(domain, "test/a");
  a_options.user_data = "identity of a";
  ParticipantOptions b_options = options(domain, "test/b");
  b_options.user_data = std::string("b\0with a nul", 12);
  Participant a(a_options);
  Participant b(b_options);
  Participant quiet(options(domain, "test/quiet"));  // no user data

  const std::vector<PeerParticipant> seen_by_a = peers_once(a, 2);
  ASSERT_EQ(seen_by_a.size(), 2u);
  const auto find = [](const std::vector<PeerParticipant>& peers, const std::string& name) {
    const auto it = std::find_if(peers.begin(), peers.end(), [&](const PeerParticipant& p) { return p.name == name; });
    return it == peers.end() ? std::optional<PeerParticipant>() : std::optional<PeerParticipant>(*it);
  };
  ASSERT_TRUE(find(seen_by_a, "test/b"));
  EXPECT_EQ(find(seen_by_a, "test/b")->user_data, b_options.user_data);
  ASSERT_TRUE(find(seen_by_a, "test/quiet"));
  EXPECT_EQ(find(seen_by_a, "test/quiet")->user_data, "");
  EXPECT_FALSE(find(seen_by_a, "test/a")) << "a participant is not its own peer";
  EXPECT_EQ(find(peers_once(quiet, 2), "test/a").value_or(PeerParticipant{}).user_data, "identity of a");
}

TEST(Participant, AGoneParticipantLeavesThePeers) {
  const std::int32_t domain = test_domain(24);
  Participant a(options(domain, "test/stays"));
  {
    Participant b(options(domain, "test/leaves"));
    ASSERT_EQ(peers_once(a, 1).size(), 1u);
  }
  const auto until = std::chrono::steady_clock::now() + kDiscoveryTimeout;
  while (!a.peers().empty() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(10ms);
  EXPECT_TRUE(a.peers().empty()) << "a participant deleted cleanly is gone from its peers' lists";
}

TEST(Participant, TooMuchUserDataIsRefused) {
  ParticipantOptions o = options(test_domain(24), "test/chatty");
  o.user_data.assign(kMaxUserData + 1, 'x');
  EXPECT_THROW(Participant{o}, Error);
}

}  // namespace
}  // namespace upwash::dds::testing
