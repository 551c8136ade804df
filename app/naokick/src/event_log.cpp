#include "naokick/app/event_log.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

namespace naokick::app {

EventLog::EventLog() : thread_([this](std::stop_token st) { run(st); }) {}

EventLog::~EventLog() {
  thread_.request_stop();
  thread_.join();
}

void EventLog::run(std::stop_token stop) {
  auto print = [](const Event& e) {
    switch (e.kind) {
      case EventKind::StateChanged:
        spdlog::info("frame {}: {} -> {}", e.frame, motion::stateName(e.from),
                     motion::stateName(e.to));
        break;
      case EventKind::Connected:
        spdlog::info("frame {}: connected to LoLA", e.frame);
        break;
      case EventKind::Disconnected:
        spdlog::warn("frame {}: LoLA socket lost; reconnecting", e.frame);
        break;
      case EventKind::FaultyFrame:
        spdlog::warn(
            "frame {}: sensor frame failed to decode ({} so far); holding the last safe command",
            e.frame, e.value);
        break;
      case EventKind::Overrun:
        spdlog::warn("frame {}: tick overran its budget: {} us", e.frame, e.value);
        break;
      case EventKind::Info:
        break;
    }
  };
  Event e;
  for (;;) {
    while (ring_.pop(e)) print(e);
    if (stop.stop_requested()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  while (ring_.pop(e)) print(e);
  if (const auto d = dropped_.load()) spdlog::warn("{} log events were dropped (ring full)", d);
}

}  // namespace naokick::app
