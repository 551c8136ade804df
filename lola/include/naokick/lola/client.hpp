#pragma once
// The LoLA client: a Unix stream socket that only moves bytes. The motion thread blocks in
// receive() — LoLA is the clock — and answers every frame with send(). Sends never block: a
// reply the socket takes only in part is finished on later calls, before any new reply, and a
// LoLA that has not taken it within sendDeadline has stopped reading: the connection is
// dropped and counted. When LoLA goes away (it restarts) the client reconnects with back-off.

#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <chrono>
#include <cstdint>
#include <span>
#include <string>

#include "naokick/lola/frame_reader.hpp"

namespace naokick::lola {

struct ClientOptions {
  std::chrono::milliseconds pollTimeout{100};  // receive() returns Timeout after this long
  std::chrono::milliseconds backoffMin{10};    // first reconnect wait
  std::chrono::milliseconds backoffMax{200};   // back-off doubles up to this
  std::chrono::milliseconds sendDeadline{50};  // a part-written reply must be done by then
};

/// At most this many reads per receive(): a LoLA that floods cannot keep the loop reading.
inline constexpr int kMaxReadsPerReceive = 16;

enum class SendResult : std::uint8_t {
  Sent,     // the whole reply is in the socket
  Pending,  // part of it is; the rest goes out in later receive()/send() calls
  Skipped,  // the previous reply is still part-written: this one is not sent (never interleaved)
  Failed    // not connected, or the socket failed or stalled: disconnected
};

enum class ReceiveStatus : std::uint8_t {
  Frame,        // a valid frame is in `out`: answer it
  FaultyFrame,  // a frame came but failed to decode: answer it with a safe command
  Timeout,      // nothing within pollTimeout (connected or not); call again
  Connected,    // a (re)connection was made; frames follow
  Disconnected  // the socket closed or failed; the next call reconnects
};

struct ClientStats {
  std::uint64_t connects = 0;
  std::uint64_t disconnects = 0;
  std::uint64_t sendFailures = 0;    // sends that failed or found no connection
  std::uint64_t partialSends = 0;    // replies the socket took only in part at first
  std::uint64_t skippedReplies = 0;  // replies not sent: the previous one was still part-written
  std::uint64_t stalledPeers = 0;    // connections dropped: LoLA stopped reading (sendDeadline)
  ReaderStats reader;
};

class Client {
 public:
  Client(std::string socketPath, ClientOptions options = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  /// Blocks for at most about pollTimeout (or one back-off wait when disconnected).
  /// Allocation-free once connected; not real-time in the sense of bounded time (it waits).
  ReceiveStatus receive(SensorFrame& out);
  /// Real-time safe: never blocks, allocates nothing (a part-written reply is kept in a fixed
  /// buffer). See SendResult.
  SendResult send(std::span<const char> bytes);
  /// Stale and faulty frames go to `recorder` as they are read (null: none). Not real-time.
  void setRecorder(FrameLogWriter* recorder) { reader_.setRecorder(recorder); }

  /// The raw bytes of the frame receive() last returned, for recording.
  std::span<const char> lastFrameBytes() const { return reader_.lastFrameBytes(); }
  bool connected() const { return socket_.is_open(); }
  /// Connections dropped because LoLA stopped reading (ClientStats::stalledPeers).
  std::uint64_t stalledPeers() const { return stats_.stalledPeers; }
  ClientStats stats() const;
  const std::string& socketPath() const { return path_; }

 private:
  bool tryConnect();
  void disconnect();
  void flushPending();
  /// Reads what is queued (at most kMaxReadsPerReceive reads), decoding as it goes. False when
  /// the connection closed or failed.
  bool readQueued();

  std::string path_;
  ClientOptions options_;
  boost::asio::io_context io_;
  boost::asio::local::stream_protocol::socket socket_;
  FrameReader reader_;
  FrameDecoder decoder_;
  std::chrono::milliseconds backoff_;
  ClientStats stats_;
  std::array<char, kMaxFrameBytes> pending_{};  // the unsent rest of a part-written reply
  std::size_t pendingBegin_ = 0;
  std::size_t pendingEnd_ = 0;
  std::chrono::steady_clock::time_point pendingSince_{};
};

}  // namespace naokick::lola
