#include "naokick/fakelola/reply_stream.hpp"

#include <cstring>

namespace naokick::fakelola {

std::span<char> ReplyStream::writable() {
  if (begin_ > 0) {  // keep the unread bytes at the front
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) end_ = 0;  // cannot happen: next() drains anything ≥ kMaxFrameBytes
  return {buffer_.data() + end_, buffer_.size() - end_};
}

bool ReplyStream::next(Reply& out) {
  if (begin_ == end_) return false;
  const std::span<const char> pending(buffer_.data() + begin_, end_ - begin_);
  frame_ = lola::ActuatorFrame{};
  const lola::DecodeResult r = decoder_.decodeActuator(pending, frame_);
  if (r.fault == lola::DecodeFault::Incomplete) return false;
  out.decode = r;
  if (!r.framed()) {  // not msgpack (or endless): the whole lump is one malformed reply
    out.outcome = ReplyOutcome::Malformed;
    out.keyMask = 0;
    out.bytes = pending;
    begin_ = end_;
    return true;
  }
  out.outcome = classifyReply(r, frame_, limits_);
  out.keyMask = r.keyMask;
  out.bytes = pending.first(r.consumed);
  begin_ += r.consumed;
  return true;
}

}  // namespace naokick::fakelola
