#include "naokick/physics/sim_source.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "naokick/fakelola/clock.hpp"
#include "naokick/fakelola/sitting_pose.hpp"
#include "naokick/model/center_of_mass.hpp"
#include "naokick/model/forward_kinematics.hpp"
#include "naokick/model/rotation.hpp"

namespace naokick::physics {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Stiffness 0 at the stand: nothing is driven until a client says so.
fakelola::JointCommand limpAt(const lola::JointArray<double>& q) {
  fakelola::JointCommand c{};
  for (std::size_t i = 0; i < q.size(); ++i) c.position[i] = static_cast<float>(q[i]);
  return c;
}

double headingDeg(const Eigen::Vector3d& v) { return std::atan2(v.y(), v.x()) * kDeg; }

nlohmann::json toJson(const BallImpact& i) {
  if (i.firstS < 0.0) return nullptr;
  // The horizontal parts: the ball rolls on the ground.
  return {{"impulse_ns", i.impulseNs.head<2>().norm()},
          {"impulse_deg", headingDeg(i.impulseNs)},
          {"normal_deg", headingDeg(i.normalImpulseNs)},
          {"start_s", i.firstS},
          {"duration_s", i.lastS - i.firstS},
          {"kicking_foot", i.leftFoot ? "left" : "right"},
          {"foot_speed_mps", i.footSpeedMps},
          {"ball_speed_after_contact_mps", i.ballSpeedAfterMps}};
}

nlohmann::json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

double wrapDeg(double d) {
  d = std::remainder(d, 360.0);
  return d <= -180.0 ? d + 360.0 : d;
}

/// The target's distance from the ball's rest, whether the ball rolled that far, and where it
/// ended from the target; null without a target.
nlohmann::json targetJson(const SimOutcome& o) {
  if (!o.targetM) return nullptr;
  const double distance = (*o.targetM - o.ball.restXyM).norm();
  return {{"target_xy_m", {o.targetM->x(), o.targetM->y()}},
          {"target_distance_m", distance},
          {"reached_target", o.ball.kicked && o.ball.distanceM >= distance},
          {"stop_to_target_m", (*o.targetM - o.ball.finalXyM).norm()}};
}

/// A walk's record, from the release to the client's last frame, null before a release: the
/// torso's [x, y, yaw_deg] at both ends (world frame) and its path; the feet's slips while they
/// bore weight (foot_slips.hpp), summed and the largest in one tick; and the fall, as above.
nlohmann::json walkJson(const SimOutcome& o) {
  const TorsoTrack& t = o.torso;
  if (t.empty()) return nullptr;
  auto pose = [](const GroundPose3& p) { return nlohmann::json{p[0], p[1], p[2] * kDeg}; };
  auto feet = [](auto of) { return nlohmann::json{{"left", of(0)}, {"right", of(1)}}; };
  const FootSlips& s = o.slips;
  return {{"torso_start", pose(t.start())},
          {"torso_end", pose(t.end())},
          {"path_m", t.pathM()},
          {"slip_m", feet([&s](int f) { return s.slipM(f); })},
          {"max_slip_step_m", feet([&s](int f) { return s.maxStepM(f); })},
          {"slip_turn_deg", feet([&s](int f) { return s.turnRad(f) * kDeg; })},
          {"bearing_ticks", feet([&s](int f) { return s.bearingTicks(f); })},
          {"fell", o.fell},
          {"fell_at_s", o.fellAtS}};
}

/// Each push as asked for, with its impulse and how long it acted on the body.
nlohmann::json pushesJson(const std::vector<Push>& pushes) {
  nlohmann::json out = nlohmann::json::array();
  for (const Push& p : pushes)
    out.push_back({{"t_s", p.atS},
                   {"force_n", {p.forceN.x(), p.forceN.y()}},
                   {"duration_s", p.durationS},
                   {"impulse_ns", p.impulseNs()},
                   {"applied_s", p.appliedS}});
  return out;
}

}  // namespace

nlohmann::json toJson(const SimOutcome& o) {
  return {
      {"released", o.released},
      {"released_at_s", o.releasedAtS},
      {"fell", o.fell},
      {"fell_at_s", o.fellAtS},
      {"max_tilt_deg", o.maxTiltDeg},
      {"simulated_s", o.simulatedS},
      {"ball", fakelola::toJson(o.ball)},
      {"impact", toJson(o.impact)},
      {"target", targetJson(o)},
      {"support_foot",
       {{"turn_deg", numberOrNull(o.supportTurnDeg)}, {"slide_m", numberOrNull(o.supportSlideM)}}},
      {"walk", walkJson(o)},
      {"pushes", pushesJson(o.pushes)},
      {"without_client", o.withoutClientS > 0.0
                             ? nlohmann::json{{"simulated_s", o.withoutClientS},
                                              {"fell", o.fellWithoutClient},
                                              {"fell_at_s", o.fellWithoutClientAtS},
                                              {"max_tilt_deg", o.maxTiltWithoutClientDeg}}
                             : nlohmann::json()}};
}

std::string toText(const SimOutcome& o) {
  std::string t = "sim: ";
  t += o.released
           ? fmt::format("released at {:.2f} s, {:.2f} s simulated", o.releasedAtS, o.simulatedS)
           : std::string("never released (the legs were never stiff)");
  t += o.fell ? fmt::format("; FELL at {:.2f} s", o.fellAtS) : std::string("; stood");
  t += fmt::format(" (max torso tilt {:.1f} deg)\n", o.maxTiltDeg);
  if (o.withoutClientS > 0.0)
    t += fmt::format(
        "sim: {:.2f} s simulated after the client went, its last command held: {} "
        "(max torso tilt {:.1f} deg)\n",
        o.withoutClientS,
        o.fellWithoutClient ? fmt::format("FELL at {:.2f} s", o.fellWithoutClientAtS)
                            : std::string("stayed"),
        o.maxTiltWithoutClientDeg);
  for (const Push& p : o.pushes)
    t += fmt::format(
        "sim: push ({:.1f}, {:.1f}) N at {:.3f} s for {:.3f} s ({:.2f} N·s), acted {:.3f} s\n",
        p.forceN.x(), p.forceN.y(), p.atS, p.durationS, p.impulseNs(), p.appliedS);
  const auto& b = o.ball;
  if (!b.kicked) return t + "sim: ball not kicked\n";
  const BallImpact& i = o.impact;
  if (i.firstS >= 0.0) {
    t += fmt::format(
        "sim: the feet pushed the ball {:.1f} mN·s over {:.0f} ms from {:.3f} s: normal {:.2f} "
        "deg, "
        "with friction {:.2f} deg\n",
        1000.0 * i.impulseNs.head<2>().norm(), 1000.0 * (i.lastS - i.firstS), i.firstS,
        headingDeg(i.normalImpulseNs), headingDeg(i.impulseNs));
    t += fmt::format(
        "sim: foot at {:.2f} m/s, ball {:.2f} m/s after the contact; the support foot turned "
        "{:.2f} deg and slid {:.1f} mm\n",
        i.footSpeedMps, i.ballSpeedAfterMps, o.supportTurnDeg, 1000.0 * o.supportSlideM);
  }
  return t +
         fmt::format(
             "sim: ball kicked at {:.2f} s: direction {:.2f} deg ({}, {} points, rms {:.1f} mm), "
             "speed {:.2f} m/s, {:.2f} m from its place{}\n",
             b.contactTimeS, b.directionDeg, b.fitMethod, b.fitPoints, 1000.0 * b.fitRmsM,
             b.speedMps, b.distanceM, b.rolling ? ", still rolling" : "");
}

SimSource::SimSource(const SimScene& scene, const Eigen::Vector2d& ballXyM,
                     fakelola::ChestPresses presses)
    : body_(scene.mjcf, scene.physics, scene.limits, scene.robot.motors),
      physics_(scene.physics),
      presses_(std::move(presses)),
      delay_(static_cast<std::size_t>(scene.physics.commandDelayFrames),
             limpAt(scene.stand.jointsRad)),
      stepPushN_(static_cast<std::size_t>(scene.physics.stepsPerFrame())),
      slips_(kBearingWeightFraction * kGravityMps2 * model::totalMassKg(scene.robot)),
      frame_(fakelola::standingStillTemplate()),
      robot_(scene.robot) {
  body_.reset(scene.stand, ballXyM);
  frame_.position = body_.jointPositions();
}

bool SimSource::legsStiff(const fakelola::JointCommand& c) const {
  for (std::size_t i = lola::index(lola::Joint::LHipYawPitch);
       i <= lola::index(lola::Joint::RAnkleRoll); ++i) {
    if (!(c.stiffness[i] >= physics_.releaseStiffness)) return false;
  }
  return true;
}

std::span<const char> SimSource::nextFrame(std::uint64_t frame) {
  nextFrame_ = frame + 1;
  const fakelola::JointCommand& cmd = delay_.step();
  const double frameTimeS = static_cast<double>(frame) * lola::kCycleS;
  if (!released_ && legsStiff(cmd)) {
    released_ = true;
    releasedAtS_ = frameTimeS;
    soleAtRelease_ = {soleInWorld(true), soleInWorld(false)};
  }
  if (released_) stepBody(frame, cmd);
  const Eigen::Vector3d ball = body_.ballPositionM();
  ballTrack_.add(frameTimeS, ball.head<2>());

  frame_.position = body_.jointPositions();
  frame_.stiffness = cmd.stiffness;
  if (released_) {
    const Eigen::Vector3f acc = body_.accelerometer();
    const Eigen::Vector3f gyro = body_.gyroscope();
    const Eigen::Vector2f angles = body_.torsoAngles();
    frame_.accelerometer = {acc.x(), acc.y(), acc.z()};
    frame_.gyroscope = {gyro.x(), gyro.y(), gyro.z()};
    frame_.angles = {angles.x(), angles.y()};
    frame_.fsr = body_.fsr(robot_.fsr);
  }  // held: the still, upright template values
  frame_.touch[static_cast<std::size_t>(lola::Touch::ChestButton)] = presses_.value(frame);
  if (trace_.size() < traceCapacity_) addTraceRow(frameTimeS, ball, cmd);
  if (!lola::encodeSensor(frame_, buffer_)) return {};  // cannot happen: 896 bytes
  return buffer_.bytes();
}

void SimSource::stepBody(std::uint64_t frame, const fakelola::JointCommand& cmd) {
  const double frameTimeS = static_cast<double>(frame) * lola::kCycleS;
  body_.setServoCommand(cmd.position, cmd.stiffness);
  const double dtS = physics_.timestepS;
  for (std::size_t k = 0; k < stepPushN_.size(); ++k)
    stepPushN_[k] = pushes_.apply(frameTimeS + (static_cast<double>(k) + 0.5) * dtS, dtS);
  body_.stepFrame(stepPushN_);
  const double tilt = body_.torsoTiltRad();
  double& maxTilt = withoutClient_ ? maxTiltWithoutClientRad_ : maxTiltRad_;
  bool& fell = withoutClient_ ? fellWithoutClient_ : fell_;
  double& fellAt = withoutClient_ ? fellWithoutClientAtS_ : fellAtS_;
  maxTilt = std::max(maxTilt, tilt);
  if (!withoutClient_) {
    // mj_step leaves the contacts and the bodies' poses of one state (its last step's start),
    // so each centre of pressure is read in the foot frame it belongs with.
    torso_.add(body_.torsoInWorld());
    slips_.add({body_.soleContact(true), body_.soleContact(false)},
               {body_.footInWorld(true), body_.footInWorld(false)});
  }
  if (!fell && tilt * kDeg > physics_.fallTiltDeg) {
    fell = true;
    fellAt = frameTimeS;
  }
}

Eigen::Isometry3d SimSource::soleInWorld(bool left) const {
  return body_.footInWorld(left) * Eigen::Translation3d(0.0, 0.0, -robot_.footHeightM);
}

void SimSource::setSupportFoot(SimOutcome& o) const {
  if (o.impact.firstS < 0.0 || !released_) return;
  const bool left = !o.impact.leftFoot;
  const Eigen::Isometry3d& before = soleAtRelease_[left ? 0 : 1];
  const Eigen::Isometry3d now = soleInWorld(left);
  o.supportTurnDeg = wrapDeg(
      (model::rpyFromRotation(now.linear()).z() - model::rpyFromRotation(before.linear()).z()) *
      kDeg);
  o.supportSlideM = (now.translation() - before.translation()).head<2>().norm();
}

void SimSource::addTraceRow(double timeS, const Eigen::Vector3d& ball,
                            const fakelola::JointCommand& cmd) {
  std::array<float, 11> err{};
  for (std::size_t k = 0; k < err.size(); ++k) {
    const std::size_t i = lola::index(lola::Joint::LHipYawPitch) + k;
    err[k] = frame_.position[i] - cmd.position[i];
  }
  const Eigen::Vector2f a = body_.torsoAngles();
  const auto& f = frame_.fsr;
  const auto tilt = [](const Eigen::Isometry3d& t) {
    return Eigen::Vector2d(model::rpyFromRotation(t.linear()).head<2>());
  };
  lola::JointArray<double> q{};
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = cmd.position[i];
  const Eigen::Vector3d planCom = model::comInSole(robot_, q, model::Side::Left);
  Eigen::Isometry3d lSole = body_.footInWorld(true);
  lSole = lSole * Eigen::Translation3d(0.0, 0.0, -robot_.footHeightM);
  const Eigen::Vector3d simCom = lSole.inverse() * body_.comInWorldM();
  // Where the kicking (right) sole is against the support (left) sole: what the joints ask
  // for against what the body does, so a swing's miss can be told from a support foot's tip.
  namespace kin = model;
  const auto xyzYaw = [](const Eigen::Isometry3d& t) {
    return Eigen::Vector4d(t.translation().x(), t.translation().y(), t.translation().z(),
                           kin::rpyFromRotation(t.linear()).z());
  };
  const Eigen::Isometry3d planRInL =
      kin::soleInTorso(robot_, kin::Side::Left, kin::legAngles(q, kin::Side::Left)).inverse() *
      kin::soleInTorso(robot_, kin::Side::Right, kin::legAngles(q, kin::Side::Right));
  Eigen::Isometry3d rSole = body_.footInWorld(false);
  rSole = rSole * Eigen::Translation3d(0.0, 0.0, -robot_.footHeightM);
  const Eigen::Isometry3d simRInL = lSole.inverse() * rSole;
  trace_.push_back({timeS, body_.torsoInWorld().translation(), Eigen::Vector3d(a.x(), a.y(), 0.0),
                    body_.footInWorld(true).translation(), body_.footInWorld(false).translation(),
                    ball, body_.comInWorldM(), body_.torsoTiltRad(), f[0] + f[1] + f[2] + f[3],
                    f[4] + f[5] + f[6] + f[7], err, tilt(body_.footInWorld(true)),
                    tilt(body_.footInWorld(false)), planCom, simCom, xyzYaw(planRInL),
                    xyzYaw(simRInL), kin::rpyFromRotation(lSole.linear()).z()});
}

void SimSource::command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) {
  delay_.command(reply, keyMask);
}

void SimSource::keepTrace(std::size_t maxFrames) {
  traceCapacity_ = maxFrames;
  trace_.reserve(maxFrames);
}

bool SimSource::writeTrace(const std::string& path) const {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fputs(
      "t_s,torso_x,torso_y,torso_z,torso_roll,torso_pitch,lankle_x,lankle_y,lankle_z,"
      "rankle_x,rankle_y,rankle_z,ball_x,ball_y,ball_z,com_x,com_y,com_z,tilt_deg,lfoot_kg,rfoot_"
      "kg",
      f);
  for (std::size_t k = 0; k < 11; ++k)
    std::fprintf(f, ",err_%s",
                 std::string(lola::name(static_cast<lola::Joint>(
                                 lola::index(lola::Joint::LHipYawPitch) + k)))
                     .c_str());
  std::fputs(
      ",lfoot_roll,lfoot_pitch,rfoot_roll,rfoot_pitch,plan_com_lsole_x,plan_com_lsole_y,"
      "plan_com_lsole_z,sim_com_lsole_x,sim_com_lsole_y,sim_com_lsole_z,plan_rsole_x,plan_rsole_y,"
      "plan_rsole_z,plan_rsole_yaw,sim_rsole_x,sim_rsole_y,sim_rsole_z,sim_rsole_yaw,lfoot_yaw\n",
      f);
  const auto v = [f](const Eigen::Vector3d& p) {
    std::fprintf(f, ",%.5f,%.5f,%.5f", p.x(), p.y(), p.z());
  };
  for (const TraceRow& r : trace_) {
    std::fprintf(f, "%.3f", r.t);
    v(r.torso);
    std::fprintf(f, ",%.5f,%.5f", r.torsoRpy.x(), r.torsoRpy.y());
    v(r.lAnkle);
    v(r.rAnkle);
    v(r.ball);
    v(r.com);
    std::fprintf(f, ",%.3f,%.3f,%.3f", r.tilt * kDeg, r.lLoadKg, r.rLoadKg);
    for (const float e : r.legErrorRad) std::fprintf(f, ",%.4f", e);
    std::fprintf(f, ",%.4f,%.4f,%.4f,%.4f", r.lFootTilt.x(), r.lFootTilt.y(), r.rFootTilt.x(),
                 r.rFootTilt.y());
    v(r.planComInLSole);
    v(r.simComInLSole);
    for (const auto* p : {&r.planRSoleInLSole, &r.simRSoleInLSole})
      std::fprintf(f, ",%.5f,%.5f,%.5f,%.5f", p->x(), p->y(), p->z(), p->w());
    std::fprintf(f, ",%.5f\n", r.lFootYaw);
  }
  return std::fclose(f) == 0;
}

void SimSource::runWithoutClient(double seconds) {
  const auto frames = static_cast<std::uint64_t>(std::ceil(seconds / lola::kCycleS));
  withoutClient_ = true;
  // The command delay repeats the last command it was given.
  for (std::uint64_t k = 0; k < frames; ++k) (void)nextFrame(nextFrame_);
  withoutClientS_ += static_cast<double>(frames) * lola::kCycleS;
}

SimOutcome SimSource::outcome() const {
  SimOutcome o;
  o.released = released_;
  o.releasedAtS = releasedAtS_;
  o.fell = fell_;
  o.fellAtS = fellAtS_;
  o.maxTiltDeg = maxTiltRad_ * kDeg;
  o.simulatedS = body_.timeS();
  o.ball = ballTrack_.outcome();
  o.impact = body_.ballImpact();
  setSupportFoot(o);
  o.targetM = targetM_;
  o.withoutClientS = withoutClientS_;
  o.fellWithoutClient = fellWithoutClient_;
  o.fellWithoutClientAtS = fellWithoutClientAtS_;
  o.maxTiltWithoutClientDeg = maxTiltWithoutClientRad_ * kDeg;
  o.torso = torso_;
  o.slips = slips_;
  o.pushes = pushes_.pushes();
  return o;
}

}  // namespace naokick::physics
