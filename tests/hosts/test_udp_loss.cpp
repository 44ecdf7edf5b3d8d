// A lossy LAN drops what it says it drops: a burst of UDP datagrams between
// two namespaces loses about the rule's share, in the rule's direction only.
// The share is checked within a wide band (1000 datagrams at 20 %: the
// binomial's standard deviation is 1.3 %, the band 10-30 % is 8 of them).
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>
#include <thread>

#include "host_lan.h"
#include "test_domain.h"

using namespace shoal::test;

namespace {

// A UDP socket made inside a namespace; it stays there whoever uses it. Made
// on a thread of its own, as setns moves only the calling thread.
int udp_socket_in(const std::string& ns) {
  int fd = -1;
  std::string error;
  std::thread([&] {
    const int nsfd = ::open(("/run/netns/" + ns).c_str(), O_RDONLY | O_CLOEXEC);
    if (nsfd < 0 || ::setns(nsfd, CLONE_NEWNET) != 0) {
      error = "cannot enter " + ns;
    } else {
      fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    }
    if (nsfd >= 0) ::close(nsfd);
  }).join();
  if (fd < 0) throw std::runtime_error(error.empty() ? "socket() failed in " + ns : error);
  return fd;
}

sockaddr_in address(const std::string& ip, int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  ::inet_pton(AF_INET, ip.c_str(), &a.sin_addr);
  return a;
}

/// Datagrams of `count` sent from `from` to `to` that arrived. Sent in
/// batches that fit the receiver's 1 MiB buffer (so none is lost to it), each
/// drained until the LAN has been quiet for 100 ms: what has not come by then
/// was dropped.
int delivered(const HostLan& lan, const std::string& from, const std::string& to, int count) {
  const int tx = udp_socket_in(lan.namespace_of(from));
  const int rx = udp_socket_in(lan.namespace_of(to));
  const sockaddr_in at = address(lan.address_of(to), 7399);  // below every DDS domain's ports
  const int buffer = 1 << 20;
  ::setsockopt(rx, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  if (::bind(rx, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0)
    throw std::runtime_error("cannot bind " + lan.address_of(to) + ":7399");
  int got = 0;
  constexpr int kBatch = 200;
  for (int sent = 0; sent < count;) {
    for (int i = 0; i < kBatch && sent < count; ++i, ++sent)
      ::sendto(tx, &sent, sizeof sent, 0, reinterpret_cast<const sockaddr*>(&at), sizeof at);
    pollfd p{rx, POLLIN, 0};
    char buf[64];
    while (::poll(&p, 1, 100) > 0)
      if (::recv(rx, buf, sizeof buf, 0) > 0) ++got;
  }
  ::close(tx);
  ::close(rx);
  return got;
}

class LossyLan : public ::testing::Test {
 protected:
  void SetUp() override {
    prefix_ = "shoal-l" + std::to_string(test_domain_id());
    HostLan::remove_leftovers(prefix_);
    lan_ = std::make_unique<HostLan>(prefix_, test_domain_id(), std::vector<std::string>{"a", "b"});
  }
  void TearDown() override {
    lan_.reset();
    EXPECT_EQ(HostLan::remove_leftovers(prefix_), 0);
  }
  std::string prefix_;
  std::unique_ptr<HostLan> lan_;
};

constexpr int kDatagrams = 1000;

}  // namespace

TEST_F(LossyLan, InboundLossDropsAboutItsShareAndOnlyInbound) {
  ASSERT_EQ(delivered(*lan_, "a", "b", 200), 200) << "the LAN loses datagrams with no rule";
  lan_->set_udp_loss("b", 20, HostLan::Direction::inbound);
  const int to_b = delivered(*lan_, "a", "b", kDatagrams);
  const int from_b = delivered(*lan_, "b", "a", kDatagrams);
  const double lost = 100.0 * (kDatagrams - to_b) / kDatagrams;
  std::printf(
      "[ lossy ] 20 %% inbound on b: a->b lost %.1f %%, b->a lost %d of %d; nft dropped %ld\n",
      lost, kDatagrams - from_b, kDatagrams, lan_->udp_dropped("b"));
  EXPECT_GT(lost, 10.0);
  EXPECT_LT(lost, 30.0);
  EXPECT_EQ(from_b, kDatagrams) << "inbound loss on b dropped what b sent";
  EXPECT_EQ(lan_->udp_dropped("b"), kDatagrams - to_b) << "what was lost is what the rule dropped";
}

TEST_F(LossyLan, BothDirectionsDropOnTheWayOutAndInAndZeroRemovesTheRule) {
  lan_->set_udp_loss("a", 20, HostLan::Direction::both);
  const double out = 100.0 * (kDatagrams - delivered(*lan_, "a", "b", kDatagrams)) / kDatagrams;
  const double in = 100.0 * (kDatagrams - delivered(*lan_, "b", "a", kDatagrams)) / kDatagrams;
  std::printf("[ lossy ] 20 %% both ways on a: a->b lost %.1f %%, b->a lost %.1f %%\n", out, in);
  EXPECT_GT(out, 10.0);
  EXPECT_LT(out, 30.0);
  EXPECT_GT(in, 10.0);
  EXPECT_LT(in, 30.0);
  lan_->set_udp_loss("a", 0, HostLan::Direction::both);
  EXPECT_EQ(delivered(*lan_, "a", "b", 200), 200);
  EXPECT_EQ(lan_->udp_dropped("a"), 0);
}

TEST_F(LossyLan, APercentageOutsideZeroToHundredIsRefused) {
  EXPECT_THROW(lan_->set_udp_loss("a", 101, HostLan::Direction::inbound), std::invalid_argument);
  EXPECT_THROW(lan_->set_udp_loss("a", -1, HostLan::Direction::inbound), std::invalid_argument);
  EXPECT_THROW(lan_->set_udp_loss("nowhere", 5, HostLan::Direction::inbound),
               std::invalid_argument);
}
