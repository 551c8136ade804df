#pragma once
// A misbehaving LoLA for the client and signal tests: a Unix socket server on its own thread
// that accepts every connection and then, per connection, stays silent, sends frames and never
// reads, sends half a frame, or floods. (fakelola is the well-behaved stand-in.)

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace naokick::test {

enum class PeerBehaviour {
  Silent,           // accepts, never sends, never reads
  SendsNeverReads,  // a frame every 12 ms, never reads
  HalfFrame,        // `frames` frames every 12 ms (reading replies), then half a frame, silence
  Floods,           // frames as fast as the socket takes them, replies read and thrown away
};

class LolaPeer {
 public:
  LolaPeer(std::string path, PeerBehaviour behaviour, std::vector<char> frame, int frames = 0)
      : path_(std::move(path)), behaviour_(behaviour), frame_(std::move(frame)), frames_(frames) {
    listener_ = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof(addr.sun_path) - 1);
    ::unlink(path_.c_str());
    if (::bind(listener_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
        ::listen(listener_, 4) != 0) {
      throw std::runtime_error("cannot listen on " + path_);
    }
    thread_ = std::thread([this] { serve(); });
  }
  ~LolaPeer() {
    stop_ = true;
    thread_.join();
    for (int fd : connections_) ::close(fd);
    ::close(listener_);
    ::unlink(path_.c_str());
  }
  LolaPeer(const LolaPeer&) = delete;
  LolaPeer& operator=(const LolaPeer&) = delete;

  int accepted() const { return accepted_.load(); }
  long long framesSent() const { return framesSent_.load(); }

 private:
  void serve() {
    int fd = -1;
    auto next = std::chrono::steady_clock::now();
    int sent = 0;
    while (!stop_) {
      pollfd pfd{listener_, POLLIN, 0};
      if (::poll(&pfd, 1, behaviour_ == PeerBehaviour::Floods && fd >= 0 ? 0 : 2) > 0) {
        fd = ::accept(listener_, nullptr, nullptr);  // the newest connection is served
        connections_.push_back(fd);
        ++accepted_;
        sent = 0;
      }
      if (fd < 0) continue;
      const auto now = std::chrono::steady_clock::now();
      switch (behaviour_) {
        case PeerBehaviour::Silent:
          break;
        case PeerBehaviour::SendsNeverReads:
          if (now >= next) {
            next = now + std::chrono::milliseconds(12);
            sendFrame(fd, frame_.size());
          }
          break;
        case PeerBehaviour::HalfFrame:
          drain(fd);
          if (now >= next && sent <= frames_) {
            next = now + std::chrono::milliseconds(12);
            sendFrame(fd, sent < frames_ ? frame_.size() : frame_.size() / 2);
            ++sent;
          }
          break;
        case PeerBehaviour::Floods:
          drain(fd);
          for (int k = 0; k < 64; ++k) sendFrame(fd, frame_.size());
          break;
      }
    }
  }
  /// Whole frames only, so that the stream stays valid: waits for room (while not stopped).
  void sendFrame(int fd, std::size_t n) {
    for (std::size_t at = 0; at < n && !stop_;) {
      const ssize_t k = ::send(fd, frame_.data() + at, n - at, MSG_DONTWAIT | MSG_NOSIGNAL);
      if (k > 0) {
        at += static_cast<std::size_t>(k);
        continue;
      }
      if (k < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return;  // the client went
      pollfd pfd{fd, POLLOUT, 0};
      ::poll(&pfd, 1, 10);
    }
    ++framesSent_;
  }
  static void drain(int fd) {
    char buf[8192];
    while (::recv(fd, buf, sizeof buf, MSG_DONTWAIT) > 0) {
    }
  }

  std::string path_;
  PeerBehaviour behaviour_;
  std::vector<char> frame_;
  int frames_;
  int listener_ = -1;
  std::vector<int> connections_;
  std::atomic<bool> stop_{false};
  std::atomic<int> accepted_{0};
  std::atomic<long long> framesSent_{0};
  std::thread thread_;
};

}  // namespace naokick::test
