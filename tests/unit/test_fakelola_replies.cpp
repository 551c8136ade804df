// The reply side as pure classes: classification of actuator frames, the byte stream that
// frames them, and the latency / missed-cycle / extra-reply accounting.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <msgpack.hpp>
#include <sstream>

#include "fixtures.hpp"
#include "naokick/fakelola/reply_accounting.hpp"
#include "naokick/fakelola/reply_outcome.hpp"
#include "naokick/fakelola/reply_stream.hpp"
#include "naokick/fakelola/report.hpp"
#include "naokick/fakelola/summary.hpp"
#include "naokick/lola/encode.hpp"
#include "naokick/model/joint_limits.hpp"

namespace naokick::fakelola {
namespace {

using lola::ActuatorFrame;
using lola::ActuatorKey;
using lola::Joint;
using namespace std::chrono_literals;

model::JointLimits realLimits() {
  return model::loadJointLimits(std::string(NAOKICK_CONFIG_DIR) + "/joints.yaml");
}

/// A command inside every limit: the middle of each joint's range.
ActuatorFrame validCommand(const model::JointLimits& limits) {
  ActuatorFrame f;
  for (std::size_t i = 0; i < lola::kJointCount; ++i) {
    f.position[i] = static_cast<float>((limits[i].minRad + limits[i].maxRad) / 2);
    f.stiffness[i] = 1.0F;
  }
  return f;
}

std::vector<char> encode(const ActuatorFrame& f,
                         lola::ActuatorKeyMask keys = lola::kAllActuatorKeys) {
  lola::FrameBuffer buf;
  EXPECT_TRUE(encodeActuator(f, buf, keys));
  return {buf.bytes().begin(), buf.bytes().end()};
}

/// A hand-built map {key: [n values]} packed by `packOne`.
template <typename PackOne>
std::vector<char> oneKey(const std::string& key, std::size_t n, PackOne packOne) {
  std::stringstream ss;
  msgpack::packer<std::stringstream> p(ss);
  p.pack_map(1);
  p.pack(key);
  p.pack_array(static_cast<std::uint32_t>(n));
  for (std::size_t i = 0; i < n; ++i) packOne(p, i);
  const std::string s = ss.str();
  return {s.begin(), s.end()};
}

void packHalf(msgpack::packer<std::stringstream>& p, std::size_t) { p.pack_float(0.5F); }

ReplyOutcome judge(const std::vector<char>& bytes, const model::JointLimits& limits) {
  ReplyStream stream(limits);
  auto into = stream.writable();
  EXPECT_LE(bytes.size(), into.size());
  std::memcpy(into.data(), bytes.data(), bytes.size());
  stream.commit(bytes.size());
  Reply r;
  EXPECT_TRUE(stream.next(r));
  EXPECT_FALSE(stream.next(r));
  return r.outcome;
}

class Classify : public ::testing::Test {
 protected:
  model::JointLimits limits = realLimits();
};

TEST_F(Classify, AValidFullCommand) {
  EXPECT_EQ(judge(encode(validCommand(limits)), limits), ReplyOutcome::Valid);
}

TEST_F(Classify, TheAllKeysFixtureIsOutOfLimits) {
  // Its Position is all 0.0, but the elbow rolls cannot reach 0 (LElbowRoll ≤ −0.0349,
  // RElbowRoll ≥ 0.0349): a robot would not get there.
  EXPECT_EQ(judge(test::readBytes("lola-actuator-all-keys.msgpack"), limits),
            ReplyOutcome::OutOfLimits);
}

TEST_F(Classify, LimitsAreCheckedOnlyWhenPositionIsSent) {
  ActuatorFrame f = validCommand(limits);
  f.position[Joint::LKneePitch] = 3.0F;
  EXPECT_EQ(judge(encode(f), limits), ReplyOutcome::OutOfLimits);
  EXPECT_EQ(
      judge(encode(f, static_cast<lola::ActuatorKeyMask>(lola::keyBit(ActuatorKey::Stiffness))),
            limits),
      ReplyOutcome::Valid);
  EXPECT_EQ(firstOutOfLimits(f.position, limits), Joint::LKneePitch);
}

TEST_F(Classify, LimitsAreComparedInFloat32) {
  ActuatorFrame f = validCommand(limits);
  f.position[Joint::RKneePitch] = static_cast<float>(limits[Joint::RKneePitch].maxRad);
  f.position[Joint::LKneePitch] = static_cast<float>(limits[Joint::LKneePitch].minRad);
  EXPECT_EQ(judge(encode(f), limits), ReplyOutcome::Valid);
  f.position[Joint::RKneePitch] = std::nextafter(f.position[Joint::RKneePitch], 10.0F);
  EXPECT_EQ(judge(encode(f), limits), ReplyOutcome::OutOfLimits);
}

TEST_F(Classify, IntsAndDoublesAreWrongType) {
  EXPECT_EQ(judge(oneKey("Stiffness", 25, [](auto& p, std::size_t) { p.pack_int(1); }), limits),
            ReplyOutcome::WrongType);
  EXPECT_EQ(
      judge(oneKey("Stiffness", 25, [](auto& p, std::size_t) { p.pack_double(0.5); }), limits),
      ReplyOutcome::WrongType);
  EXPECT_EQ(judge(oneKey("Stiffness", 25, packHalf), limits), ReplyOutcome::Valid);
  // The msgpack-c trap from the facts: an integral float packed the ordinary way may go out as
  // an int, which LoLA does not take (whether it does depends on the msgpack-c version).
  const auto zero = oneKey("Stiffness", 25, [](auto& p, std::size_t) { p.pack_float(0.0F); });
  const ReplyOutcome zeroOutcome = judge(zero, limits);
  EXPECT_EQ(zeroOutcome,
            zero[1 + 10 + 3] == '\xca' ? ReplyOutcome::Valid : ReplyOutcome::WrongType);
}

TEST_F(Classify, WrongLengthUnknownKeyNaN) {
  EXPECT_EQ(judge(oneKey("Stiffness", 24, packHalf), limits), ReplyOutcome::WrongLength);
  EXPECT_EQ(judge(oneKey("RHipYawPitch", 1, packHalf), limits), ReplyOutcome::UnknownKey);
  EXPECT_EQ(judge(oneKey("Position", 25,
                         [](auto& p, std::size_t i) {
                           p.pack_float(i == 7 ? std::numeric_limits<float>::quiet_NaN() : 0.1F);
                         }),
                  limits),
            ReplyOutcome::NaN);
}

TEST_F(Classify, EverythingElseIsMalformed) {
  EXPECT_EQ(judge({'\xc1'}, limits), ReplyOutcome::Malformed);  // never used in msgpack
  EXPECT_EQ(judge({'\x93', '\x01', '\x02', '\x03'}, limits), ReplyOutcome::Malformed);  // an array
  std::stringstream ss;  // a duplicate key
  msgpack::packer<std::stringstream> p(ss);
  p.pack_map(2);
  for (int k = 0; k < 2; ++k) {
    p.pack(std::string("Chest"));
    p.pack_array(3);
    for (int i = 0; i < 3; ++i)
      p.pack_float(0.5F);  // not 0.0: msgpack-c ≥ 4.1.2 packs that as an int
  }
  const std::string s = ss.str();
  EXPECT_EQ(judge({s.begin(), s.end()}, limits), ReplyOutcome::Malformed);
}

TEST_F(Classify, OutcomeNames) {
  EXPECT_EQ(outcomeName(ReplyOutcome::NaN), "nan");
  EXPECT_EQ(outcomeName(ReplyOutcome::OutOfLimits), "out_of_limits");
  EXPECT_EQ(outcomeOf(lola::DecodeFault::MissingKey), ReplyOutcome::Malformed);
  EXPECT_EQ(outcomeOf(lola::DecodeFault::NonFinite), ReplyOutcome::NaN);
}

void feed(ReplyStream& s, std::span<const char> bytes) {
  auto into = s.writable();
  ASSERT_LE(bytes.size(), into.size());
  std::memcpy(into.data(), bytes.data(), bytes.size());
  s.commit(bytes.size());
}

TEST(ReplyStream, ShortReadsWaitForTheRest) {
  const auto limits = realLimits();
  const auto frame = encode(validCommand(limits));
  ASSERT_EQ(frame.size(), lola::kActuatorFrameBytes);
  ReplyStream s(limits);
  Reply r;
  feed(s, std::span(frame).first(300));
  EXPECT_FALSE(s.next(r));
  feed(s, std::span(frame).subspan(300));
  ASSERT_TRUE(s.next(r));
  EXPECT_EQ(r.outcome, ReplyOutcome::Valid);
  EXPECT_EQ(r.bytes.size(), frame.size());
  EXPECT_EQ(r.keyMask, lola::kAllActuatorKeys);
  EXPECT_EQ(s.frame().position, validCommand(limits).position);
  EXPECT_FALSE(s.next(r));
  EXPECT_EQ(s.buffered(), 0U);
}

TEST(ReplyStream, SeveralFramesInOneRead) {
  const auto limits = realLimits();
  auto bytes = encode(validCommand(limits));
  const auto partial = oneKey("Stiffness", 25, packHalf);
  bytes.insert(bytes.end(), partial.begin(), partial.end());
  bytes.insert(bytes.end(), partial.begin(), partial.begin() + 5);  // and the start of a third
  ReplyStream s(limits);
  feed(s, bytes);
  Reply r;
  ASSERT_TRUE(s.next(r));
  EXPECT_EQ(r.keyMask, lola::kAllActuatorKeys);
  ASSERT_TRUE(s.next(r));
  EXPECT_EQ(r.outcome, ReplyOutcome::Valid);
  EXPECT_EQ(r.keyMask, lola::keyBit(ActuatorKey::Stiffness));
  EXPECT_EQ(s.frame().stiffness[Joint::RHand], 0.5F);
  EXPECT_FALSE(s.next(r));
  EXPECT_EQ(s.buffered(), 5U);
}

TEST(ReplyStream, GarbageIsOneMalformedReplyAndThenTheStreamRecovers) {
  const auto limits = realLimits();
  ReplyStream s(limits);
  const std::vector<char> garbage = {'\xc1', 'x', 'y'};
  feed(s, garbage);
  Reply r;
  ASSERT_TRUE(s.next(r));
  EXPECT_EQ(r.outcome, ReplyOutcome::Malformed);
  EXPECT_EQ(r.bytes.size(), 3U);
  EXPECT_FALSE(s.next(r));
  feed(s, encode(validCommand(limits)));
  ASSERT_TRUE(s.next(r));
  EXPECT_EQ(r.outcome, ReplyOutcome::Valid);
}

TEST(ReplyStream, AFaultyFrameIsSkippedByItsLength) {
  const auto limits = realLimits();
  ReplyStream s(limits);
  feed(s, oneKey("Stiffness", 25, [](auto& p, std::size_t) { p.pack_double(0.5); }));
  feed(s, oneKey("Stiffness", 25, packHalf));
  Reply r;
  ASSERT_TRUE(s.next(r));
  EXPECT_EQ(r.outcome, ReplyOutcome::WrongType);
  ASSERT_TRUE(s.next(r));
  EXPECT_EQ(r.outcome, ReplyOutcome::Valid);
}

TEST(ReplyAccounting, LatencyFromSendToReply) {
  ReplyAccounting a(16);
  const Clock::time_point t0{};
  a.frameSent(t0, t0 + 150us);
  EXPECT_EQ(a.replyArrived(t0 + 1150us, ReplyOutcome::Valid), ReplyRole::First);
  a.cycleEnded();
  a.frameSent(t0 + 12ms, t0 + 12ms + 50us);
  EXPECT_EQ(a.replyArrived(t0 + 12ms + 2050us, ReplyOutcome::Valid), ReplyRole::First);
  a.cycleEnded();
  ASSERT_EQ(a.latenciesUs().size(), 2U);
  EXPECT_DOUBLE_EQ(a.latenciesUs()[0], 1000.0);
  EXPECT_DOUBLE_EQ(a.latenciesUs()[1], 2000.0);
  ASSERT_EQ(a.sendJitterUs().size(), 2U);
  EXPECT_DOUBLE_EQ(a.sendJitterUs()[0], 150.0);
  EXPECT_DOUBLE_EQ(a.sendJitterUs()[1], 50.0);
  EXPECT_EQ(a.counts().framesSent, 2U);
  EXPECT_EQ(a.counts().repliesValid, 2U);
  EXPECT_EQ(a.counts().missedCycles, 0U);
}

TEST(ReplyAccounting, NoReplyBeforeTheNextFrameIsAMissedCycle) {
  ReplyAccounting a(16);
  const Clock::time_point t0{};
  a.frameSent(t0, t0);
  a.cycleEnded();  // frame 1 is due, frame 0 had no reply
  a.frameSent(t0 + 12ms, t0 + 12ms);
  // The late reply to frame 0 arrives now: it counts for frame 1 (replies carry no number).
  EXPECT_EQ(a.replyArrived(t0 + 13ms, ReplyOutcome::Valid), ReplyRole::First);
  a.frameSent(t0 + 24ms, t0 + 24ms);  // frameSent closes the cycle by itself too
  a.frameSent(t0 + 36ms, t0 + 36ms);
  EXPECT_EQ(a.counts().missedCycles, 2U);  // frames 0 and 2
  EXPECT_EQ(a.counts().repliesValid, 1U);
  EXPECT_DOUBLE_EQ(a.latenciesUs()[0], 1000.0);
}

TEST(ReplyAccounting, ExtraRepliesAndInvalidOnes) {
  ReplyAccounting a(16);
  const Clock::time_point t0{};
  EXPECT_EQ(a.replyArrived(t0, ReplyOutcome::Valid), ReplyRole::Extra);  // before any frame
  a.frameSent(t0, t0);
  EXPECT_EQ(a.replyArrived(t0 + 1ms, ReplyOutcome::WrongType), ReplyRole::First);
  EXPECT_EQ(a.replyArrived(t0 + 2ms, ReplyOutcome::Valid), ReplyRole::Extra);
  EXPECT_EQ(a.replyArrived(t0 + 3ms, ReplyOutcome::NaN), ReplyRole::Extra);
  a.cycleEnded();
  const ReplyCounts& c = a.counts();
  EXPECT_EQ(c.extraReplies, 3U);
  EXPECT_EQ(c.repliesValid, 0U);  // the frame's (first) reply was invalid
  EXPECT_EQ(c.missedCycles, 0U);  // but it was answered
  EXPECT_EQ(c.invalid(ReplyOutcome::WrongType), 1U);
  EXPECT_EQ(c.invalid(ReplyOutcome::NaN), 1U);
  EXPECT_EQ(a.latenciesUs().size(), 1U);
}

TEST(ReplyAccounting, StoppingBeforeTheNextDeadlineIsNotAMiss) {
  const Clock::time_point t0{};
  ReplyAccounting early(16);
  early.frameSent(t0, t0);
  early.abandon(t0 + 5ms, t0 + 12ms);
  EXPECT_EQ(early.counts().missedCycles, 0U);
  ReplyAccounting late(16);
  late.frameSent(t0, t0);
  late.abandon(t0 + 12ms, t0 + 12ms);
  EXPECT_EQ(late.counts().missedCycles, 1U);
  late.abandon(t0 + 30ms, t0 + 12ms);  // nothing open any more
  EXPECT_EQ(late.counts().missedCycles, 1U);
}

TEST(Summary, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const Summary s = summarize(v);
  EXPECT_EQ(s.count, 100U);
  EXPECT_DOUBLE_EQ(s.p50, 50.0);
  EXPECT_DOUBLE_EQ(s.p99, 99.0);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  const Summary none = summarize({});
  EXPECT_EQ(none.count, 0U);
  EXPECT_EQ(none.max, 0.0);
  EXPECT_DOUBLE_EQ(summarize(std::vector<double>{7.0}).p99, 7.0);
}

TEST(Summary, P999IsTheNearestRankOfOneInAThousand) {
  std::vector<double> v;
  for (int i = 1; i <= 10000; ++i) v.push_back(i);
  EXPECT_DOUBLE_EQ(summarize(v).p999, 9990.0);  // the 10th worst of 10 000
  v.resize(100);
  EXPECT_DOUBLE_EQ(summarize(v).p999, 100.0);  // fewer than 1000 samples: the worst
  EXPECT_DOUBLE_EQ(summarize({}).p999, 0.0);
}

TEST(Histogram, OneMicrosecondBinsOnlyWhereThereAreSamples) {
  const std::vector<double> v{3.2, 3.9, 4.0, 120.5, -0.5, std::nan("")};
  const auto bins = histogram(v);
  ASSERT_EQ(bins.size(), 4U);
  EXPECT_EQ(bins[0].lower, -1);  // floor, so an early sample is not folded into bin 0
  EXPECT_EQ(bins[0].count, 1U);
  EXPECT_EQ(bins[1].lower, 3);
  EXPECT_EQ(bins[1].count, 2U);
  EXPECT_EQ(bins[2].lower, 4);
  EXPECT_EQ(bins[3].lower, 120);
  EXPECT_TRUE(histogram({}).empty());
  const auto wide = histogram(v, 10);
  ASSERT_EQ(wide.size(), 3U);
  EXPECT_EQ(wide[1].lower, 0);
  EXPECT_EQ(wide[1].count, 3U);
  EXPECT_EQ(wide[2].lower, 120);
}

TEST(Report, JsonHasTheAgreedKeys) {
  ReplyAccounting a(16);
  const Clock::time_point t0{};
  a.frameSent(t0, t0 + 10us);
  a.replyArrived(t0 + 500us, ReplyOutcome::OutOfLimits);
  a.replyArrived(t0 + 600us, ReplyOutcome::Valid);
  Report r = makeReport(a);
  r.clientsConnected = 1;
  r.finalMeasuredPosition[Joint::RHand] = 0.25F;
  r.finalCommandedStiffness[Joint::HeadYaw] = 1.0F;
  const nlohmann::json j = toJson(r);
  EXPECT_EQ(j["frames_sent"], 1);
  EXPECT_EQ(j["replies_valid"], 0);
  EXPECT_EQ(j["missed_cycles"], 0);
  EXPECT_EQ(j["clients_connected"], 1);
  for (const char* k : {"p50", "p99", "p999", "max", "mean"})
    EXPECT_TRUE(j["latency_us"].contains(k)) << k;
  for (const char* k : {"p50", "p99", "p999", "max"})
    EXPECT_TRUE(j["send_jitter_us"].contains(k)) << k;
  EXPECT_DOUBLE_EQ(j["latency_us"]["max"].get<double>(), 490.0);
  EXPECT_EQ(j["latency_histogram_us"]["bin_us"], 1);
  ASSERT_EQ(j["latency_histogram_us"]["bins"].size(), 1U);
  EXPECT_EQ(j["latency_histogram_us"]["bins"][0][0], 490);
  EXPECT_EQ(j["latency_histogram_us"]["bins"][0][1], 1);
  ASSERT_EQ(j["send_jitter_histogram_us"]["bins"].size(), 1U);
  EXPECT_EQ(j["send_jitter_histogram_us"]["bins"][0][0], 10);
  for (const char* k : {"wrong_type", "wrong_length", "unknown_key", "nan", "out_of_limits",
                        "malformed", "extra_replies"}) {
    EXPECT_TRUE(j["invalid_replies"].contains(k)) << k;
  }
  EXPECT_EQ(j["invalid_replies"]["out_of_limits"], 1);
  EXPECT_EQ(j["invalid_replies"]["extra_replies"], 1);
  ASSERT_EQ(j["final_measured_position"].size(), 25U);
  EXPECT_FLOAT_EQ(j["final_measured_position"][24].get<float>(), 0.25F);
  ASSERT_EQ(j["final_commanded_stiffness"].size(), 25U);
  EXPECT_FLOAT_EQ(j["final_commanded_stiffness"][0].get<float>(), 1.0F);
  EXPECT_FALSE(toText(r).empty());
}

}  // namespace
}  // namespace naokick::fakelola
