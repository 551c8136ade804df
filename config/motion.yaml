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

plausibility:
  # Each sensor frame is judged before use (docs/safety.md). A frame with a value the body cannot
  # report counts as a faulty frame (the last safe command is repeated, the fault named and
  # counted); safety.lost_frames_limp of them in a row sit the robot down.
  joint_range_margin_rad: 0.15  # beyond joints.yaml's limits (the recorded sitting frame reads
                                # HeadPitch 0.034 and LKneePitch 0.021 rad beyond them)
  joint_speed_margin: 4.0       # × the joint's no-load speed between consecutive frames
  max_acceleration_m_s2: 160.0  # |accelerometer|: ±16 g, beyond a MEMS full scale
  max_gyro_rad_s: 35.0          # |gyroscope|: ±2000 °/s, a MEMS gyro's full scale
  fsr_mass_margin: 4.0          # the 8 FSRs' sum (kg) ≤ this × the robot's mass
  min_temperature_c: -20.0      # joint temperatures
  max_temperature_c: 150.0

deadline:
  # Every motion ends by its planned duration plus margin_s or it is a named fault (sit down, or
  # go limp when sitting down is what failed). A stand-up, sit-down or fall path longer than
  # max_path_s is refused: from a plausible pose no path needs it (the longest joint range at its
  # speed is ≈ 1 s a segment).
  margin_s: 1.0
  max_path_s: 10.0

robot_limits:
  # Joint temperatures: warn at 68 °C, sit down and go limp at 74 °C — the levels of Aldebaran's
  # own ROS driver (ros-naoqi/naoqi_driver src/converters/diagnostics.cpp: temperature_warn_level_
  # 68, temperature_error_level_ 74). LoLA's Status per joint (nao_sensor_msgs JointStatuses.msg:
  # 1 hot, 2 very hot: stiffness reduced > 30 %, 3 critical: stiffness 0): warn at 1, sit at 2,
  # while the joints can still carry the robot down.
  temperature_warn_c: 68.0
  temperature_critical_c: 74.0
  status_warn: 1
  status_critical: 2
  # Battery charge (0–1): naoqi_driver reports "almost empty" at ≤ 30 % (its ERROR level; ≤ 60 %
  # is its WARN "discharging"): warn there. No team's figure for stopping was found: 10 % is this
  # project's choice, minutes before the robot shuts down, enough to sit.
  battery_warn: 0.30
  battery_critical: 0.10
  confirm_frames: 42        # 0.5 s in a row before a level counts: one reading is not a trend

fall:
  # The torso tilted beyond tilt_rad from upright (LoLA Angles, or the accelerometer's direction)
  # for confirm_frames in a row: stop the motion, legs soft, head and arms in, then limp.
  # 45°: team NUST's "falling" level (team-nust-robocup FallDetector.cpp: 45° falling, 60° fallen,
  # from the accelerometer); a kick tilts the torso by < 0.2 rad.
  enabled: true
  tilt_rad: 0.785
  confirm_frames: 3
  leg_stiffness: 0.1
  upper_stiffness: 0.4
  hold_s: 1.0
  head_pitch_falling_forward_rad: -0.6   # head back, the face away from the ground
  head_pitch_falling_backward_rad: 0.45  # chin to the chest, the back of the head off the ground
  shoulder_pitch_rad: 1.5   # arms in along the body (left arm; the right mirrored)
  shoulder_roll_rad: 0.1
  elbow_yaw_rad: 0.0
  elbow_roll_rad: -0.3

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
  # A leg's correction once both feet are down is let go by this share a frame (a leg in the
  # air is let go of at once). 1.0: at once. Gradual release was tried for the walk, whose support
  # changes every step (the support ankle's pitch jumps up to 0.069 rad in a tick there, and the
  # safety filter holds it to the joint's speed): in the physics body's soak (scripts/walk-soak
  # --seeds 1-10 --walk-for 120) 0.1 fell 8 times of 10, 0.3 4 times, 1.0 3 times (simulated).
  release_per_frame: 1.0
  # The support foot's centre of pressure from its FSRs (nao_v6.yaml fsr) against the plan's
  # ZMP (moved into the sensors' rectangle: they can place a CoP nowhere else): an error past
  # the dead band makes the ankle (pitch) and hip (roll, roll_hip_share) give way toward the
  # measured CoP, so that the sole stays flat. Inert below cop_min_load_kg on the support foot,
  # while the swing foot still carries that much, and for a plan without a ZMP (the stand, the
  # sit-down). OFF (gains 0) by default: in the physics body it holds the support foot
  # (Table II: turned 0.12° instead of 0.52°; a 1.2 m/s swing: 0.6° instead of 11.4°) but moves
  # the body the plan does not know of, and Table II's ball went 1.4° low (13/20 within ±1.5°
  # instead of 19/20). 0.5 rad/m each and a 0.010 m band are what was measured
  # (docs/physics.md, "The centre of pressure").
  cop_dead_band_m: 0.010
  cop_pitch_gain_rad_per_m: 0.0
  cop_roll_gain_rad_per_m: 0.0
  cop_min_load_kg: 1.0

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

servo_lead:
  # The kick is commanded this far ahead of its plan: each joint's command is its planned angle
  # plus lead_s × its planned speed, inside its limits and speed (kick/servo_lead.hpp). The
  # servos follow a moving command late, and the kick's swing lost its speed to that lag. A
  # CALIBRATION of the module to its body, measured in the physics body on Table II, 20 kicks
  # (docs/kick.md, "The servo lead"): 0 → the ball at 1.00 m/s, 19.77°; 0.024 → 1.25 m/s,
  # 19.12° (θ 19.36°); longer leads kick faster and lower. On a robot, calibrate on yours.
  # 0 turns it off.
  lead_s: 0.024
