#include "naokick/fakelola/reply_accounting.hpp"

namespace naokick::fakelola {
namespace {

double micros(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

}  // namespace

ReplyAccounting::ReplyAccounting(std::size_t reserveFrames) {
  latenciesUs_.reserve(reserveFrames);
  jitterUs_.reserve(reserveFrames);
}

void ReplyAccounting::frameSent(Clock::time_point deadline, Clock::time_point sentAt) {
  if (open_) cycleEnded();
  ++counts_.framesSent;
  jitterUs_.push_back(micros(sentAt - deadline));
  sentAt_ = sentAt;
  open_ = true;
  answered_ = false;
}

ReplyRole ReplyAccounting::replyArrived(Clock::time_point at, ReplyOutcome outcome) {
  ++counts_.byOutcome[static_cast<std::size_t>(outcome)];
  if (!open_ || answered_) {
    ++counts_.extraReplies;
    return ReplyRole::Extra;
  }
  answered_ = true;
  latenciesUs_.push_back(micros(at - sentAt_));
  if (outcome == ReplyOutcome::Valid) ++counts_.repliesValid;
  return ReplyRole::First;
}

void ReplyAccounting::cycleEnded() {
  if (open_ && !answered_) ++counts_.missedCycles;
  open_ = false;
}

void ReplyAccounting::abandon(Clock::time_point now, Clock::time_point nextDeadline) {
  if (open_ && !answered_ && now >= nextDeadline) ++counts_.missedCycles;
  open_ = false;
}

}  // namespace naokick::fakelola
