#include "naokick/lola/client.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

namespace naokick::lola {

namespace asio = boost::asio;
using stream = asio::local::stream_protocol;
using Clock = std::chrono::steady_clock;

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
  pendingBegin_ = pendingEnd_ = 0;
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
  pendingBegin_ = pendingEnd_ = 0;
  ++stats_.disconnects;
}

bool Client::readQueued() {
  for (int reads = 0; reads < kMaxReadsPerReceive; ++reads) {
    const std::span<char> to = reader_.writable();
    const ssize_t n = ::recv(socket_.native_handle(), to.data(), to.size(), MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;  // all read
    if (n <= 0) return false;                                             // closed or failed
    reader_.commit(static_cast<std::size_t>(n));
    reader_.decode(decoder_);  // as it comes: the buffer never fills with valid frames
  }
  return true;
}

ReceiveStatus Client::receive(SensorFrame& out) {
  if (!socket_.is_open()) {
    if (tryConnect()) return ReceiveStatus::Connected;
    std::this_thread::sleep_for(backoff_);
    backoff_ = std::min(backoff_ * 2, options_.backoffMax);
    return ReceiveStatus::Timeout;
  }
  const auto deadline = Clock::now() + options_.pollTimeout;
  for (;;) {
    // Wait with a timeout (poll), then read what is there: the thread never hangs on a dead peer.
    // While a reply is part-written, wait for room to finish it too, at most until its deadline.
    const bool pending = pendingEnd_ > pendingBegin_;
    auto until = deadline;
    if (pending) until = std::min(until, pendingSince_ + options_.sendDeadline);
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(until - Clock::now());
    pollfd pfd{socket_.native_handle(), static_cast<short>(POLLIN | (pending ? POLLOUT : 0)), 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::max<std::int64_t>(left.count(), 0)));
    if (ready < 0 && errno != EINTR) {
      disconnect();
      return ReceiveStatus::Disconnected;
    }
    if (pending) {
      flushPending();
      if (!socket_.is_open()) return ReceiveStatus::Disconnected;
    }
    if (ready > 0 && (pfd.revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      if (!readQueued()) {
        disconnect();
        return ReceiveStatus::Disconnected;
      }
      switch (reader_.takeNewest(decoder_, out)) {
        case TakeResult::Frame:
          return ReceiveStatus::Frame;
        case TakeResult::FaultyFrame:
          return ReceiveStatus::FaultyFrame;
        case TakeResult::Nothing:
          break;  // a short read: wait for the rest
      }
    }
    if (Clock::now() >= deadline) return ReceiveStatus::Timeout;
  }
}

/// Writes what the socket takes of the part-written reply; past its deadline LoLA has stopped
/// reading and the connection goes.
void Client::flushPending() {
  while (pendingEnd_ > pendingBegin_) {
    const ssize_t n = ::send(socket_.native_handle(), pending_.data() + pendingBegin_,
                             pendingEnd_ - pendingBegin_, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      ++stats_.sendFailures;
      disconnect();
      return;
    }
    if (n <= 0) break;
    pendingBegin_ += static_cast<std::size_t>(n);
  }
  if (pendingEnd_ == pendingBegin_) {
    pendingBegin_ = pendingEnd_ = 0;
    return;
  }
  if (Clock::now() - pendingSince_ >= options_.sendDeadline) {
    ++stats_.stalledPeers;
    disconnect();
  }
}

SendResult Client::send(std::span<const char> bytes) {
  if (!socket_.is_open()) {
    ++stats_.sendFailures;
    return SendResult::Failed;
  }
  if (pendingEnd_ > pendingBegin_) {
    flushPending();
    if (!socket_.is_open()) return SendResult::Failed;
    if (pendingEnd_ > pendingBegin_) {
      ++stats_.skippedReplies;
      return SendResult::Skipped;
    }
  }
  const std::size_t size = std::min(bytes.size(), pending_.size());
  std::size_t sent = 0;
  while (sent < size) {
    const ssize_t n = ::send(socket_.native_handle(), bytes.data() + sent, size - sent,
                             MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (n <= 0) {
      ++stats_.sendFailures;
      disconnect();
      return SendResult::Failed;
    }
    sent += static_cast<std::size_t>(n);
  }
  if (sent == size) return SendResult::Sent;
  std::memcpy(pending_.data(), bytes.data() + sent, size - sent);
  pendingBegin_ = 0;
  pendingEnd_ = size - sent;
  pendingSince_ = Clock::now();
  ++stats_.partialSends;
  return SendResult::Pending;
}

ClientStats Client::stats() const {
  ClientStats s = stats_;
  s.reader = reader_.stats();
  return s;
}

}  // namespace naokick::lola
