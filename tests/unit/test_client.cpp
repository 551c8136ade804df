#include <gtest/gtest.h>

#include <chrono>
#include <msgpack.hpp>
#include <thread>

#include "frame_bytes.hpp"
#include "lola_peer.hpp"
#include "naokick/lola/client.hpp"
#include "temp_dir.hpp"

namespace naokick::lola {
namespace {

using Clock = std::chrono::steady_clock;
using test::LolaPeer;
using test::PeerBehaviour;

/// Connects `client` (the peer is up), within a generous bound.
void connect(Client& client) {
  SensorFrame f;
  for (int k = 0; k < 100 && !client.connected(); ++k) client.receive(f);
  ASSERT_TRUE(client.connected());
}

TEST(Client, ALoLAThatStopsReadingIsDroppedAndCountedNotWaitedFor) {
  test::TempDir dir("client");
  LolaPeer peer((dir / "lola").string(), PeerBehaviour::SendsNeverReads, test::markedFrame(1));
  Client client((dir / "lola").string());
  connect(client);
  const std::vector<char> reply(786, 0x01);
  Clock::duration worst{};
  int sent = 0;
  SendResult r = SendResult::Sent;
  const auto giveUp = Clock::now() + std::chrono::seconds(20);
  while (client.stats().stalledPeers == 0 && Clock::now() < giveUp) {
    const auto t0 = Clock::now();
    r = client.send(reply);
    worst = std::max(worst, Clock::now() - t0);
    if (r == SendResult::Sent) ++sent;
    if (r != SendResult::Sent) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(client.stats().stalledPeers, 1U) << "after " << sent << " replies";
  EXPECT_FALSE(client.connected());
  EXPECT_GT(sent, 10) << "the socket's buffer took some before it filled";
  EXPECT_GE(client.stats().partialSends + client.stats().skippedReplies, 1U);
  // Each send returns at once (the deadline is 50 ms; 1 s is 20 times that).
  EXPECT_LT(worst, std::chrono::seconds(1));
}

TEST(Client, APartWrittenReplyIsFinishedBeforeTheNextSoTheStreamStaysValid) {
  test::TempDir dir("client");
  const std::string path = (dir / "lola").string();
  // A peer of our own here: it reads only when told to.
  const int listener = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path.c_str(), sizeof(addr.sun_path) - 1);
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  ASSERT_EQ(::listen(listener, 1), 0);
  Client client(path, ClientOptions{.pollTimeout = std::chrono::milliseconds(20),
                                    .sendDeadline = std::chrono::seconds(30)});
  SensorFrame f;
  ASSERT_EQ(client.receive(f), ReceiveStatus::Connected);
  const int peer = ::accept(listener, nullptr, nullptr);
  ASSERT_GE(peer, 0);

  // Replies of distinct contents until one is only part-written, then one more (skipped).
  std::vector<std::vector<char>> expected;
  FrameBuffer buf;
  ActuatorFrame cmd;
  SendResult r = SendResult::Sent;
  for (int k = 0; r == SendResult::Sent && k < 100000; ++k) {
    cmd.position[0] = static_cast<float>(k);
    ASSERT_TRUE(encodeActuator(cmd, buf));
    r = client.send(buf.bytes());
    if (r != SendResult::Skipped) expected.emplace_back(buf.bytes().begin(), buf.bytes().end());
  }
  ASSERT_EQ(r, SendResult::Pending);
  EXPECT_EQ(client.send(buf.bytes()), SendResult::Skipped);

  // LoLA reads again: receive() finishes the part-written reply while it waits.
  std::vector<char> received;
  std::thread reader([&] {
    char chunk[65536];
    for (;;) {
      const ssize_t n = ::recv(peer, chunk, sizeof chunk, 0);
      if (n <= 0) return;
      received.insert(received.end(), chunk, chunk + n);
    }
  });
  for (int k = 0; k < 25; ++k) client.receive(f);  // 20 ms each: nothing comes
  ::shutdown(peer, SHUT_RDWR);
  reader.join();
  ::close(peer);
  ::close(listener);

  // The bytes are exactly the replies sent, in order, each whole.
  std::vector<char> all;
  for (const auto& e : expected) all.insert(all.end(), e.begin(), e.end());
  ASSERT_EQ(received.size(), all.size());
  EXPECT_TRUE(received == all);
  FrameDecoder decoder;
  std::size_t at = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    ActuatorFrame got;
    const DecodeResult d =
        decoder.decodeActuator({received.data() + at, received.size() - at}, got);
    ASSERT_TRUE(d.ok()) << "reply " << k << ": " << d.describe();
    EXPECT_FLOAT_EQ(got.position[0], static_cast<float>(k));
    at += d.consumed;
  }
}

TEST(Client, AFloodNeitherTrapsReceiveNorThrowsValidFramesAway) {
  test::TempDir dir("client");
  LolaPeer peer((dir / "lola").string(), PeerBehaviour::Floods, test::markedFrame(4));
  Client client((dir / "lola").string());
  connect(client);
  SensorFrame f;
  int frames = 0;
  const auto t0 = Clock::now();
  for (int k = 0; k < 50; ++k) {
    const auto t = Clock::now();
    if (client.receive(f) == ReceiveStatus::Frame) ++frames;
    EXPECT_LT(Clock::now() - t, std::chrono::seconds(1)) << "receive " << k;
    client.send(std::vector<char>(10, 0));
  }
  EXPECT_EQ(frames, 50);
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(10));
  const ClientStats s = client.stats();
  EXPECT_EQ(s.reader.resyncs, 0U);
  EXPECT_EQ(s.reader.invalid, 0U);
  EXPECT_GT(s.reader.dropped, 0U) << "a flood queues frames: the older ones are stale";
}

}  // namespace
}  // namespace naokick::lola
