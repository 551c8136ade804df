#pragma once
// The LoLA client: a Unix stream socket that only moves bytes. The motion thread blocks in
// receive() — LoLA is the clock — and answers every frame with send(). When LoLA goes away
// (it restarts) the client reconnects with back-off and says so.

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
  std::uint64_t sendFailures = 0;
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
  /// Writes one whole reply. Returns false (and disconnects) on failure.
  bool send(std::span<const char> bytes);

  /// The raw bytes of the frame receive() last returned, for recording.
  std::span<const char> lastFrameBytes() const { return reader_.lastFrameBytes(); }
  bool connected() const { return socket_.is_open(); }
  ClientStats stats() const;
  const std::string& socketPath() const { return path_; }

 private:
  bool tryConnect();
  void disconnect();

  std::string path_;
  ClientOptions options_;
  boost::asio::io_context io_;
  boost::asio::local::stream_protocol::socket socket_;
  FrameReader reader_;
  FrameDecoder decoder_;
  std::chrono::milliseconds backoff_;
  ClientStats stats_;
};

}  // namespace naokick::lola
