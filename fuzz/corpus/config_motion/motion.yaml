# The tick's settings: stand-up, sit-down, safety, balance and sag. Angles in rad, times in s.
# The process's real-time set-up is in realtime.yaml.

stand:
  # The posture itself (the legs by IK, the upper body) is the robot's: nao_v6.yaml `stand`.
  duration_s: 3.0          # at least; longer where a joint would otherwise move too fast
  stiffness_ramp_s: 1.0    # 0 → full stiffness
  stiffness:               # per group, 0–1
    head: 0.6
    arms: 0.5
    legs: 0.8
    hands: 0.3

sit:
  # Down to a crouch, then the stiffness goes. Each of the `waypoints` poses is leg IK (as the
  # stand's) with the soles flat and the whole-body CoM held over the centre of the feet, the
  # hips lowered from the stand's height to the crouch's; the upper body blends from the stand's
  # to the one below. A straight joint-space move to the real robot's sitting pose (the recorded
  # fixture frame) carries the CoM 46 mm forward, near the toes: the physics body tipped
  # forward on it (docs/physics.md). The arms are the fixture's, the head centred.
  upper_body_rad:
    HeadYaw: 0.0
    HeadPitch: 0.0
    LShoulderPitch: 0.544528
    LShoulderRoll: 0.0674541
    LElbowYaw: -1.45734
    LElbowRoll: -0.0349
    LWristYaw: -0.122762
    RShoulderPitch: 0.503194
    RShoulderRoll: -0.0276539
    RElbowYaw: 1.58305
    RElbowRoll: 0.0349
    RWristYaw: -0.0997519
    LHand: 0.0188
    RHand: 0.036
  crouch:
    hip_height_m: 0.160       # hip-joint centres above the ground (the stand's: 0.220)
    torso_pitch_rad: 0.30     # forward: the torso over the feet while the hips go back
    com_forward_m: 0.0        # CoM ground point ahead of the centre of the feet
  waypoints: 10
  duration_s: 3.0
  stiffness_release_s: 0.5  # full → 0 once crouched

safety:
  speed_fraction: 0.9       # commanded change per tick ≤ this × no-load speed × 12 ms
  stiffness_rate_per_s: 2.0 # no stiffness step faster than this, up or down
  lost_frames_limp: 25      # after this many frames without a valid sensor frame, go limp

balance:
  # Single support only (a kick's traction, kick and wrap-up): the torso's measured roll and
  # pitch (LoLA Angles) minus what the planned pose gives with the support sole flat, and the
  # gyro, fed back into the support leg's ankle and hip. Tuned in the physics body (fakelola
  # --sim, docs/physics.md); inert while the gyro reads exactly zero (fakelola --echo).
  enabled: true
  # A hip (ankle) correction turns the torso one for one while the sole is flat, and the IMU
  # sees it 3 frames later: the error includes the loop's own correction. At gains of 1.0 and
  # 0.05 s that loop rang at ≈ 11 Hz in the physics body and swung the kicking foot −5…+11 mm
  # sideways before the contact (p_Ty +0.35: rolled 8.1° for θ 14.5°); at 0.7 and 0.02 s it is
  # smooth (+1.5…+3.2 mm, 13.9°), and over the paper's settings the mean |error| of one kick
  # each halved (docs/physics.md, "The balance rang").
  roll_gain: 0.7            # rad of correction per rad of torso roll error
  roll_rate_gain_s: 0.02    # rad per rad/s of gyro x
  pitch_gain: 0.7
  pitch_rate_gain_s: 0.02
  roll_hip_share: 1.0       # of the roll correction at the hip: at the ankle it tips the sole
  pitch_hip_share: 0.0      # of the pitch correction at the hip; the rest at the ankle
  max_correction_rad: 0.15
  release_per_frame: 1.0

sag:
  # Single support only: each support-leg joint's error (commanded latency_frames ago against
  # measured now) is added up into its command, so the joint comes to where the plan and the
  # balance put it. In the physics body the support hip's roll sagged 0.006 rad and put the
  # kicking foot 1.2 mm beside its planned line at the contact (docs/physics.md). Let go in
  # double support; inert while the gyro reads exactly zero (fakelola --echo).
  enabled: true
  gain_per_frame: 0.15      # stable below 2·sin(π/(2·(2·latency + 1))) = 0.445 at 3 frames
  latency_frames: 3         # LoLA's command latency (nao-v6-facts.md)
  max_correction_rad: 0.05  # per joint
  release_per_frame: 0.1
  joints: [HipRoll]
