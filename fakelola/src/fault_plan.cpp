#include "naokick/fakelola/fault_plan.hpp"

#include <cstring>
#include <limits>

#include "naokick/fakelola/frame_edit.hpp"

namespace naokick::fakelola {

FaultPlan::FaultPlan(std::vector<Fault> faults)
    : faults_(std::move(faults)), started_(faults_.size(), false) {
  for (const Fault& f : faults_) records_.push_back({f.spec, faultKindName(f.kind), f.frame, 0});
}

const Fault* FaultPlan::behaviourBefore(std::uint64_t n) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (f.kind != FaultKind::Stall && f.kind != FaultKind::StopReading) continue;
    if (started_[i] || n < f.frame) continue;
    started_[i] = true;
    records_[i].frame = n;
    return &f;
  }
  return nullptr;
}

void FaultPlan::touched(std::size_t i, std::uint64_t n) {
  if (records_[i].frames == 0) records_[i].frame = n;
  ++records_[i].frames;
  started_[i] = true;
}

std::span<const char> FaultPlan::edit(std::uint64_t n, std::span<const char> frame) {
  std::memcpy(work_.data(), frame.data(), frame.size());
  std::size_t size = frame.size();
  // Values first (in place), then the key taken out, then the widening: each sees the last.
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (!f.covers(n) || (f.kind != FaultKind::Nan && f.kind != FaultKind::Implausible)) continue;
    const float v = f.kind == FaultKind::Nan ? std::numeric_limits<float>::quiet_NaN() : f.value;
    if (setFloatElement({work_.data(), size}, f.key, f.index, v)) touched(i, n);
  }
  for (const FaultKind kind : {FaultKind::MissingKey, FaultKind::Float64}) {
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      const Fault& f = faults_[i];
      if (!f.covers(n) || f.kind != kind) continue;
      const std::span<const char> from{work_.data(), size};
      const std::size_t out = kind == FaultKind::MissingKey ? copyWithoutKey(from, f.key, spare_)
                                                            : copyWidened(from, spare_);
      if (out == 0) continue;
      std::swap(work_, spare_);
      size = out;
      touched(i, n);
    }
  }
  return {work_.data(), size};
}

FrameOut FaultPlan::hold(const Fault& burst, std::uint64_t n, std::span<const char> frame) {
  if (n == burst.frame) heldCount_ = heldBytes_ = 0;
  std::memcpy(held_.data() + heldBytes_, frame.data(), frame.size());
  heldBytes_ += frame.size();
  heldSizes_[heldCount_++] = frame.size();
  if (n - burst.frame + 1 < burst.count) return {FrameFate::Hold, {}};
  return {FrameFate::SendHeld, {held_.data(), heldBytes_}};
}

FrameOut FaultPlan::apply(std::uint64_t n, std::span<const char> frame) {
  if (faults_.empty()) return {FrameFate::Send, frame};
  const std::span<const char> bytes = edit(n, frame);
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (f.kind == FaultKind::Drop && f.covers(n)) {
      touched(i, n);
      return {FrameFate::Drop, {}};
    }
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (f.kind == FaultKind::HalfFrame && f.frame == n) {
      touched(i, n);
      return {FrameFate::SendHalfThenClose, bytes.first(bytes.size() / 2)};
    }
    if (f.kind == FaultKind::Burst && f.covers(n)) {
      touched(i, n);
      return hold(f, n, bytes);
    }
  }
  return {FrameFate::Send, bytes};
}

std::vector<FaultRecord> FaultPlan::fired() const {
  std::vector<FaultRecord> out;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (started_[i]) out.push_back(records_[i]);
  }
  return out;
}

}  // namespace naokick::fakelola
