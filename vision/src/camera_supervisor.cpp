#include "naokick/vision/camera_supervisor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <utility>

namespace naokick::vision {

namespace {

long long toMs(std::chrono::steady_clock::duration d) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(d).count();
}

}  // namespace

const char* toString(CameraEventKind kind) {
  switch (kind) {
    case CameraEventKind::Opened:
      return "opened";
    case CameraEventKind::OpenFailed:
      return "open_failed";
    case CameraEventKind::Error:
      return "error";
    case CameraEventKind::Stalled:
      return "stalled";
    case CameraEventKind::Frozen:
      return "frozen";
    case CameraEventKind::Reopened:
      return "reopened";
  }
  return "unknown";
}

SupervisorSettings supervisorSettings(const CaptureSettings& capture) {
  SupervisorSettings s;
  s.health.stallTimeout = capture.stallTimeout;
  s.health.frozenFrames = capture.frozenFrames;
  s.reopenBackoffInitial = capture.reopenBackoffInitial;
  s.reopenBackoffMax = capture.reopenBackoffMax;
  return s;
}

CameraSupervisor::CameraSupervisor(std::unique_ptr<FrameSource> source, SupervisorSettings settings,
                                   EventHandler onEvent)
    : source_(std::move(source)),
      settings_(settings),
      onEvent_(std::move(onEvent)),
      health_(settings.health),
      backoff_(settings.reopenBackoffInitial) {}

CameraSupervisor::~CameraSupervisor() {
  if (open_) source_->close();
}

void CameraSupervisor::emit(CameraEventKind kind, std::string message, Clock::time_point now) {
  if (onEvent_) onEvent_(CameraEvent{kind, std::move(message), now});
}

void CameraSupervisor::fault(CameraEventKind kind, const std::string& what, Clock::time_point now) {
  switch (kind) {
    case CameraEventKind::Error:
      ++counters_.errors;
      break;
    case CameraEventKind::Stalled:
      ++counters_.stalls;
      break;
    case CameraEventKind::Frozen:
      ++counters_.freezes;
      break;
    default:
      break;
  }
  source_->close();
  open_ = false;
  nextOpenAt_ = now + backoff_;
  const Clock::duration wait = backoff_;
  backoff_ = std::min(backoff_ * 2, settings_.reopenBackoffMax);
  emit(kind, fmt::format("{}; reopening in {} ms", what, toMs(wait)), now);
}

void CameraSupervisor::tryOpen(Clock::time_point now) {
  OpenResult r;
  try {
    r = source_->open();
  } catch (const std::exception& e) {  // a source breaking its contract still must not stop us
    r = OpenResult::failure(fmt::format("{}: open threw: {}", source_->name(), e.what()));
  }
  if (!r.ok) {
    ++counters_.openFailed;
    source_->close();
    nextOpenAt_ = now + backoff_;
    const Clock::duration wait = backoff_;
    backoff_ = std::min(backoff_ * 2, settings_.reopenBackoffMax);
    emit(CameraEventKind::OpenFailed, fmt::format("{}; next try in {} ms", r.message, toMs(wait)),
         now);
    return;
  }
  open_ = true;
  framesSinceOpen_ = 0;
  health_.reset(now);
  const CameraEventKind kind = everOpened_ ? CameraEventKind::Reopened : CameraEventKind::Opened;
  ++(kind == CameraEventKind::Reopened ? counters_.reopened : counters_.opened);
  everOpened_ = true;
  std::string message = source_->describe();
  if (!r.message.empty()) message += fmt::format(" ({})", r.message);
  emit(kind, std::move(message), now);
}

bool CameraSupervisor::poll(Clock::time_point now, cv::Mat& out) {
  if (!open_) {
    if (now >= nextOpenAt_) tryOpen(now);
    return false;
  }
  GrabResult g;
  try {
    g = source_->grab(out);
  } catch (const std::exception& e) {
    g = GrabResult::error(fmt::format("{}: grab threw: {}", source_->name(), e.what()));
  }
  switch (g.status) {
    case GrabStatus::NoFrameYet:
      ++counters_.noFrameYet;
      if (health_.stalled(now)) {
        fault(CameraEventKind::Stalled,
              fmt::format("{}: no frame for {} ms", source_->name(),
                          toMs(health_.sinceLastFrame(now))),
              now);
      }
      return false;
    case GrabStatus::Error:
      fault(CameraEventKind::Error, g.message, now);
      return false;
    case GrabStatus::Frame:
      break;
  }
  if (!isYuyvFrame(out)) {
    fault(CameraEventKind::Error,
          fmt::format("{} gave a {}×{} frame of type {}, not YUYV {}×{}", source_->name(), out.cols,
                      out.rows, cv::typeToString(out.type()), kFrameWidth, kFrameHeight),
          now);
    return false;
  }
  health_.onFrame(out, now);
  if (health_.frozen()) {
    fault(CameraEventKind::Frozen,
          fmt::format("{}: the same image for {} frames (the driver repeats its buffer)",
                      source_->name(), health_.identicalRun()),
          now);
    return false;
  }
  ++counters_.frames;
  // Healthy for as long as a freeze takes to show: the back-off starts over.
  if (++framesSinceOpen_ >= settings_.health.frozenFrames)
    backoff_ = settings_.reopenBackoffInitial;
  return true;
}

}  // namespace naokick::vision
