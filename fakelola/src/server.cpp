#include "naokick/fakelola/server.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>

#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "naokick/fakelola/clock.hpp"
#include "naokick/fakelola/fault_plan.hpp"
#include "naokick/fakelola/joint_command.hpp"
#include "naokick/fakelola/reply_accounting.hpp"
#include "naokick/fakelola/reply_stream.hpp"
#include "naokick/lola/frame_log.hpp"

namespace naokick::fakelola {

namespace asio = boost::asio;
using asio::local::stream_protocol;
using boost::system::error_code;

namespace {

/// Removes a socket file left by an earlier run; refuses to delete anything that is not a socket.
void removeStaleSocket(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;  // nothing there
  if (!S_ISSOCK(st.st_mode)) {
    throw std::runtime_error(fmt::format("'{}' exists and is not a socket; not removing it", path));
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("cannot remove stale socket '{}': {}", path, ec.message()));
}

}  // namespace

struct Server::Impl {
  Impl(ServerOptions o, SensorSource& s, const model::JointLimits& jointLimits)
      : options(std::move(o)),
        source(s),
        acceptor(io),
        socket(io),
        timer(io),
        signals(io, SIGINT, SIGTERM),
        stream(jointLimits),
        limits(jointLimits),
        plan(options.faults) {
    removeStaleSocket(options.socketPath);
    error_code ec;
    acceptor.open(stream_protocol(), ec);
    if (!ec) acceptor.bind(stream_protocol::endpoint(options.socketPath), ec);
    if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
    if (ec)
      throw std::runtime_error(
          fmt::format("cannot serve '{}': {}", options.socketPath, ec.message()));
    if (!options.recordPath.empty())
      recorder.emplace(options.recordPath);  // throws naming the file
  }

  ~Impl() {
    if (stopping) return;  // stop() removed the socket file already
    std::error_code ec;
    std::filesystem::remove(options.socketPath, ec);
  }

  Report run() {
    signals.async_wait([this](const error_code& ec, int) {
      if (!ec) stop("signal");
    });
    startAccept();
    io.run();
    Report r = makeReport(accounting);
    r.mode = options.mode;
    r.stopReason = stopReason;
    r.clientsConnected = clients;
    r.sendsSkipped = sendsSkipped;
    r.deadlinesSkipped = deadlinesSkipped;
    r.clock = options.lockstep ? "lockstep" : "realtime";
    if (options.lockstep) {  // no deadlines: a send cannot be late
      r.sendJitterUs = Summary{};
      r.sendJitterHistogram.clear();
    }
    r.finalMeasuredPosition = source.measuredPosition();
    r.finalCommandedStiffness = command.stiffness;
    if (recorder) r.recordDropped = recorder->dropped();
    r.faultsInjected = plan.fired();
    return r;
  }

  void startAccept() {
    acceptor.async_accept(socket, [this](const error_code& ec) {
      if (stopping) return;
      if (ec) {
        spdlog::warn("accept on '{}' failed: {}", options.socketPath, ec.message());
        return startAccept();
      }
      clientConnected();
    });
  }

  void clientConnected() {
    ++clients;
    ++generation;
    writing = false;
    lockstepAnswered = false;
    stream.clear();
    spdlog::info("client {} connected", clients);
    error_code ec;
    socket.non_blocking(true, ec);  // for readAvailable(); the asynchronous writes do not care
    if (ec) return clientGone(ec);
    if (!readPaused) startRead();                    // a stop_reading fault outlasts the connection
    if (options.lockstep) return lockstepAdvance();  // the first frame goes out at once
    deadline = Clock::now();  // the first frame goes out at once, then every 12 ms from here
    onDeadline(generation);
  }

  /// `byFault`: fakelola closed it itself (half_frame) and waits for the client to come back.
  void clientGone(const error_code& ec, bool byFault = false) {
    if (!socket.is_open()) return;
    const auto now = Clock::now();
    accounting.abandon(now, deadline);
    error_code ignored;
    socket.close(ignored);
    timer.cancel();
    ++generation;
    spdlog::info("client {} went away ({})", clients,
                 byFault ? "closed by a fault"
                 : ec    ? ec.message()
                         : "closed");
    if (options.exitOnDisconnect && !byFault) return stop("client_disconnected");
    startAccept();
  }

  // No read is ever pending with a buffer: startRead() only waits until the socket is readable,
  // and readAvailable() then reads without blocking. So the deadline can read what has already
  // arrived, too, before it ends the cycle (see onDeadline).
  void startRead() {
    readWaiting = true;
    socket.async_wait(stream_protocol::socket::wait_read,
                      [this, g = generation](const error_code& ec) {
                        if (g != generation || stopping) return;
                        readWaiting = false;
                        if (readPaused) return;  // stop_reading: resumeReadingIfDue() re-arms
                        if (ec) return clientGone(ec);
                        if (!readAvailable()) return;
                        // Lockstep: the open frame is answered, so the next one is due now
                        // (unless it is still being written; then the write completion sends).
                        if (options.lockstep && lockstepAnswered && !writing) lockstepAdvance();
                        if (!stopping) startRead();
                      });
  }

  /// Reads, without blocking, whatever the client has sent so far and judges it like any reply.
  /// False when the client has gone (clientGone() has run).
  bool readAvailable() {
    for (;;) {
      const std::span<char> into = stream.writable();
      error_code ec;
      const std::size_t n = socket.read_some(asio::buffer(into.data(), into.size()), ec);
      if (ec == asio::error::would_block || ec == asio::error::try_again) return true;
      if (ec) {
        clientGone(ec);
        return false;
      }
      onBytes(n);
      if (n < into.size()) return true;  // the socket had no more than this
    }
  }

  void onBytes(std::size_t n) {
    const auto now = Clock::now();
    stream.commit(n);
    Reply reply;
    while (stream.next(reply)) {
      if (recorder) record(lola::Direction::Actuator, reply.bytes);
      const ReplyRole role = accounting.replyArrived(now, reply.outcome);
      if (options.lockstep && role == ReplyRole::First) lockstepAnswered = true;
      if (reply.outcome == ReplyOutcome::Valid) {
        command.merge(stream.frame(), reply.keyMask);
        source.command(stream.frame(), reply.keyMask);
      } else if (!warnedInvalid) {
        warnedInvalid = true;  // once: a faulty client would flood the log every 12 ms
        spdlog::warn("invalid reply ({}): {} (reported once; all are counted)",
                     outcomeName(reply.outcome), describe(reply));
      }
    }
  }

  std::string describe(const Reply& reply) const {
    if (reply.outcome != ReplyOutcome::OutOfLimits) return reply.decode.describe();
    const auto joint = firstOutOfLimits(stream.frame().position, limits);
    if (!joint) return "out of limits";
    const auto& l = limits[*joint];
    return fmt::format("Position of {} = {} outside [{}, {}]", lola::name(*joint),
                       stream.frame().position[*joint], l.minRad, l.maxRad);
  }

  void record(lola::Direction d, std::span<const char> bytes) {
    while (!bytes.empty()) {  // a lump of garbage may exceed one record
      const std::size_t n = std::min(bytes.size(), lola::kMaxFrameBytes);
      recorder->push(d, bytes.first(n));
      bytes = bytes.subspan(n);
    }
  }

  void onDeadline(std::uint64_t g) {
    if (g != generation || stopping) return;
    // A reply already in the socket belongs to the frame it answers, even when fakelola itself
    // was too late to read it before this deadline (a scheduling stall): read it first, or it
    // would count as this frame's reply and this frame's reply as an extra one.
    if (!readPaused && !readAvailable()) return;
    if (stalled()) return nextDeadline(g);
    accounting.cycleEnded();  // the previous frame's time to answer is over
    if (options.maxFrames > 0 && framesSent >= options.maxFrames) return stop("frames");
    startBehaviourFaults();
    if (stalled()) return nextDeadline(g);
    resumeReadingIfDue();
    if (writing) {
      ++sendsSkipped;  // the client has not read what it was sent: LoLA would not queue more
    } else if (!sendFrame()) {
      return;
    }
    nextDeadline(g);
  }

  void nextDeadline(std::uint64_t g) {
    // Absolute deadlines: the next one is 12 ms after this one's, never 12 ms after now. If
    // fakelola itself fell a whole cycle behind, the deadlines it missed are skipped, not bunched.
    deadline += kCycle;
    const auto now = Clock::now();
    while (deadline <= now) {
      deadline += kCycle;
      ++deadlinesSkipped;
    }
    timer.expires_at(deadline);
    timer.async_wait([this, g](const error_code& ec) {
      if (!ec) onDeadline(g);
    });
  }

  // Faults (fault_plan.hpp): a stall sends nothing until it is over; stop_reading leaves the
  // socket unread (the client's replies pile up) and sends on. Both last their time, across
  // reconnects.
  bool stalled() const { return Clock::now() < stallUntil; }

  void startBehaviourFaults() {
    while (const Fault* f = plan.behaviourBefore(framesMade)) {
      const auto until =
          f->forever ? Clock::time_point::max() : Clock::now() + Clock::duration(f->duration);
      if (f->kind == FaultKind::Stall) {
        stallUntil = until;
      } else {
        readPaused = true;
        readUntil = until;
      }
      spdlog::warn("fault '{}' at frame {}", f->spec, framesMade);
    }
  }

  void resumeReadingIfDue() {
    if (!readPaused || Clock::now() < readUntil) return;
    readPaused = false;
    if (!readWaiting) startRead();
  }

  /// Sends the source's next frame, as the faults make it (edited, dropped, held for a burst,
  /// cut in half). False when the source has run out (then it has stopped).
  bool sendFrame() {
    const std::span<const char> made = source.nextFrame(framesMade);
    if (made.empty()) {
      stop("replay_end");
      return false;
    }
    const FrameOut out = plan.apply(framesMade++, made);
    const std::size_t one[] = {out.bytes.size()};
    switch (out.fate) {
      case FrameFate::Drop:
      case FrameFate::Hold:
        return true;
      case FrameFate::SendHeld:
        return write(out.bytes, plan.heldSizes(), false);
      case FrameFate::SendHalfThenClose:
        return write(out.bytes, one, true);
      case FrameFate::Send:
        break;
    }
    return write(out.bytes, one, false);
  }

  /// Writes `bytes`, frames of `sizes` back to back; `closeAfter`: then closes the connection.
  bool write(std::span<const char> bytes, std::span<const std::size_t> sizes, bool closeAfter) {
    std::memcpy(sendBuffer.data(), bytes.data(), bytes.size());
    writing = true;
    const auto sentAt = Clock::now();
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      // Lockstep has no deadline to be late for; its cycle ends when the timeout would.
      accounting.frameSent(options.lockstep ? sentAt : deadline, sentAt);
      ++framesSent;
    }
    if (options.lockstep) deadline = sentAt + options.lockstepTimeout;
    asio::async_write(socket, asio::buffer(sendBuffer.data(), bytes.size()),
                      [this, g = generation, closeAfter](const error_code& ec, std::size_t) {
                        if (g != generation || stopping) return;
                        writing = false;
                        if (ec || closeAfter) return clientGone(ec, !ec && closeAfter);
                        // Lockstep: a reply that came before the write had completed waited.
                        if (options.lockstep && lockstepAnswered) lockstepAdvance();
                      });
    if (!recorder) return true;
    std::size_t at = 0;
    for (const std::size_t n : sizes) {
      record(lola::Direction::Sensor, {sendBuffer.data() + at, n});
      at += n;
    }
    return true;
  }

  // The lockstep clock: a frame's cycle ends with its first reply (valid or not, see onBytes)
  // or when lockstepTimeout has passed without one; then the next frame goes out at once. So
  // SensorSource::nextFrame(n + 1) always follows the command() of the reply to frame n.

  /// Lockstep: the open frame's cycle is over (answered, or timed out: then it is missed).
  void lockstepAdvance() {
    lockstepAnswered = false;
    accounting.cycleEnded();
    if (options.maxFrames > 0 && framesSent >= options.maxFrames) return stop("frames");
    if (writing) {
      // Timed out with the previous frame still unsent: the client is not reading.
      ++sendsSkipped;
      deadline = Clock::now() + options.lockstepTimeout;
    } else if (!sendFrame()) {
      return;
    }
    armLockstepTimeout();
  }

  /// Lockstep: wakes at `deadline`. Re-arming cancels the previous wait; the token makes an
  /// expiry that was already queued when it was cancelled do nothing.
  void armLockstepTimeout() {
    timer.expires_at(deadline);
    timer.async_wait([this, g = generation, t = ++lockstepToken](const error_code& ec) {
      if (!ec && g == generation && t == lockstepToken && !stopping) onLockstepTimeout();
    });
  }

  void onLockstepTimeout() {
    // As at a deadline: a reply already in the socket answers the open frame.
    if (!readAvailable()) return;
    if (lockstepAnswered && writing) {  // answered: the write completion sends the next frame
      deadline = Clock::now() + options.lockstepTimeout;
      return armLockstepTimeout();
    }
    if (!lockstepAnswered && !warnedTimeout) {
      warnedTimeout = true;  // once: a stalled client would flood the log
      spdlog::warn(
          "no reply within the lockstep timeout of {} ms: sending the next frame anyway, the "
          "cycle counts as missed (reported once; all are counted)",
          options.lockstepTimeout.count());
    }
    lockstepAdvance();
  }

  void stop(const char* reason) {
    if (stopping) return;
    stopping = true;
    stopReason = reason;
    if (socket.is_open()) accounting.abandon(Clock::now(), deadline);
    error_code ignored;
    socket.close(ignored);
    acceptor.close(ignored);
    std::error_code removeError;
    std::filesystem::remove(options.socketPath, removeError);  // nobody can connect any more
    timer.cancel();
    signals.cancel(ignored);
    io.stop();
  }

  ServerOptions options;
  SensorSource& source;
  asio::io_context io;
  stream_protocol::acceptor acceptor;
  stream_protocol::socket socket;
  asio::steady_timer timer;
  asio::signal_set signals;
  ReplyStream stream;
  model::JointLimits limits;
  ReplyAccounting accounting;
  JointCommand command;
  std::optional<lola::FrameLogWriter> recorder;
  FaultPlan plan;
  std::array<char, FaultPlan::kMaxBurst * lola::kMaxFrameBytes> sendBuffer{};  // a burst's worth
  Clock::time_point stallUntil = Clock::time_point::min();  // a stall fault: silent until then
  Clock::time_point readUntil{};                            // stop_reading: unread until then
  Clock::time_point deadline{};  // the open cycle's end: next frame due, or lockstep timeout
  std::uint64_t generation = 0;  // bumped per connection: handlers of an old one do nothing
  std::uint64_t framesSent = 0;
  std::uint64_t framesMade = 0;  // frames the source produced: sent, or dropped or held by a fault
  std::uint64_t clients = 0;
  std::uint64_t sendsSkipped = 0;
  std::uint64_t deadlinesSkipped = 0;
  std::uint64_t lockstepToken = 0;  // bumped per lockstep timeout armed: older expiries do nothing
  bool writing = false;
  bool readWaiting = false;       // startRead()'s wait is pending
  bool readPaused = false;        // a stop_reading fault is on
  bool lockstepAnswered = false;  // lockstep: the open frame has had its first reply
  bool stopping = false;
  bool warnedInvalid = false;
  bool warnedTimeout = false;
  std::string stopReason = "unknown";
};

Server::Server(ServerOptions options, SensorSource& source, const model::JointLimits& limits)
    : impl_(std::make_unique<Impl>(std::move(options), source, limits)) {}
Server::~Server() = default;

Report Server::run() { return impl_->run(); }

}  // namespace naokick::fakelola
