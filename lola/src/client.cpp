#include "naokick/lola/client.hpp"

#include <poll.h>

#include <algorithm>
#include <boost/asio/write.hpp>
#include <thread>

namespace naokick::lola {

namespace asio = boost::asio;
using stream = asio::local::stream_protocol;

Client::Client(std::string socketPath, ClientOptions options)
    : path_(std::move(socketPath)), options_(options), socket_(io_), backoff_(options.backoffMin) {}

Client::~Client() { disconnect(); }

bool Client::tryConnect() {
  boost::system::error_code ec;
  socket_.connect(stream::endpoint(path_), ec);
  if (ec) {
    socket_.close(ec);
    return false;
  }
  reader_.clear();
  backoff_ = options_.backoffMin;
  ++stats_.connects;
  return true;
}

void Client::disconnect() {
  if (!socket_.is_open()) return;
  boost::system::error_code ec;
  socket_.shutdown(stream::socket::shutdown_both, ec);
  socket_.close(ec);
  reader_.clear();
  ++stats_.disconnects;
}

ReceiveStatus Client::receive(SensorFrame& out) {
  if (!socket_.is_open()) {
    if (tryConnect()) return ReceiveStatus::Connected;
    std::this_thread::sleep_for(backoff_);
    backoff_ = std::min(backoff_ * 2, options_.backoffMax);
    return ReceiveStatus::Timeout;
  }
  const auto deadline = std::chrono::steady_clock::now() + options_.pollTimeout;
  for (;;) {
    // Wait with a timeout (poll), then read what is there: the thread never hangs on a dead peer.
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd pfd{socket_.native_handle(), POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::max<std::int64_t>(left.count(), 0)));
    if (ready == 0) return ReceiveStatus::Timeout;
    if (ready < 0) {
      if (errno == EINTR) continue;  // a signal: look again
      disconnect();
      return ReceiveStatus::Disconnected;
    }
    // Drain everything queued so that only the newest frame is answered.
    do {
      boost::system::error_code ec;
      const std::size_t n =
          socket_.read_some(asio::buffer(reader_.writable().data(), reader_.writable().size()), ec);
      if (ec || n == 0) {
        disconnect();
        return ReceiveStatus::Disconnected;
      }
      reader_.commit(n);
    } while (socket_.available() > 0);
    switch (reader_.takeNewest(decoder_, out)) {
      case TakeResult::Frame:
        return ReceiveStatus::Frame;
      case TakeResult::FaultyFrame:
        return ReceiveStatus::FaultyFrame;
      case TakeResult::Nothing:
        break;  // a short read: wait for the rest
    }
  }
}

bool Client::send(std::span<const char> bytes) {
  if (!socket_.is_open()) return false;
  boost::system::error_code ec;
  asio::write(socket_, asio::buffer(bytes.data(), bytes.size()), ec);
  if (ec) {
    ++stats_.sendFailures;
    disconnect();
    return false;
  }
  return true;
}

ClientStats Client::stats() const {
  ClientStats s = stats_;
  s.reader = reader_.stats();
  return s;
}

}  // namespace naokick::lola
