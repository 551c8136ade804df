# fakelola --sim: the MuJoCo body behind the LoLA socket. The NAO's geometry and masses are NOT
# here: the model is generated from nao_v6.yaml (one source of truth), the limits and no-load
# speeds from joints.yaml. SI units: m, kg, s, rad, N·m. Every field is required.

simulation:
  timestep_s: 0.001          # 12 physics steps per 12 ms LoLA frame
  command_delay_frames: 3    # a reply to frame n first acts in frame n+3 (≈36 ms, HULKs/hulk#38)
  # The body is put down standing on the stand posture and held still (not simulated) until
  # every leg joint's delayed stiffness reaches this: a person holding the robot until the
  # module has taken over. The module's stand-up then starts from the stand it is in.
  release_stiffness: 0.5
  fall_tilt_deg: 45.0        # torso z axis this far from vertical: the robot fell

# Joint servos. The motors' stall torques and reflected rotor inertias are robot facts, in
# nao_v6.yaml `motors` (the kick planner checks its swing against the same figures). The torque
# falls linearly from stall at rest to 0 at the joint's no-load speed (joints.yaml), so no joint
# outruns its motor. The position loop's gain scales with the commanded stiffness, as LoLA's
# Stiffness scales the motor board's current limit.
servo:
  position_gain_per_stall: 20.0   # kp = stall torque × this (N·m/rad): stall at 0.05 rad error
  damping_s: 0.012                # kd = kp × this
  joint_damping_nms: 0.05         # passive viscous friction of the gear train

# The field and the ball.
ground:
  friction: 1.0              # sliding, soles on carpet
  # How soft the sole-floor contact is (MuJoCo's solref time constant). MuJoCo's default 0.02 s
  # lets the loaded edge of a sole sink so far that a 10 mm CoM margin tips the support foot
  # onto its edge in single support (an inverted pendulum on a mattress); a carpet on a hard
  # floor is far stiffer. Two physics steps at least.
  sole_contact_time_constant_s: 0.004
  # MuJoCo's friction is a soft constraint that trades slip for force: at its default
  # impedance ratio (impratio) of 1 a loaded sole creeps below its friction limit, and the feet
  # twisted 0.5° on the carpet in the kick's double-support incline. At 10 friction is ten
  # times harder than the normal contact, and the twist is 0.03° (docs/physics.md).
  friction_impedance_ratio: 10.0
  # How fast a rolling ball slows on the carpet (m/s², constant). 0.30 is B-Human's ball
  # specification (BHumanCodeRelease, BallSpecification, −0.3 m/s²) for TODAY's SPL ball (the
  # 100 mm foam ball); rUNSWift's ball filter has 0.39, NaoTH's simulator 0.27. For the paper's
  # ball (the 65 mm orange hard-plastic ball of the SPL until 2015) the one public figure found
  # is B-Human 2013's fieldDimensions.cfg (ballRadius 32.5): a viscous a = −0.5 s⁻¹ · v, i.e.
  # 0.30 m/s² at 0.6 m/s, 0.8 m/s² at 1.6 m/s. An estimate either way (docs/physics.md).
  # Written into MuJoCo as rolling friction μ_r = a · r · (1 + I/(m r²)) / g (condim 6).
  ball_rolling_deceleration_mps2: 0.30
ball:
  radius_m: 0.0325           # the paper's ball (Table I)
  # The orange street-hockey ball of the SPL until 2015 had this size; its rule books give
  # about 55 g. A thin-walled ball: I = 2/3 m r².
  mass_kg: 0.055
  sliding_friction: 0.6
  # The kick's impact: hard plastic on a hard plastic ball is over in milliseconds. MuJoCo's
  # default contact (0.02 s) let the foot push the ball along for 70 ms, slowing with the foot
  # and steered by its sway (docs/physics.md). Two physics steps at least.
  foot_contact_time_constant_s: 0.002
  # The foot–ball coefficient of restitution. No public figure for a NAO foot on the orange
  # ball was found, so 0: inelastic (critically damped contact, no bounce). A run may state
  # one (0 < e < 1): the contact's damping ratio is then ζ = −ln e / √(π² + ln² e), the ratio
  # of a spring–damper's rebound speed to its approach speed (docs/physics.md).
  foot_restitution: 0.0
  foot_friction: 0.3                # plastic on plastic

# The inertial unit in the torso frame: Aldebaran 2.8 documentation, "NAO V6 inertial unit".
imu:
  accelerometer_m: [-0.008, 0.00606, 0.027]
  gyrometer_m: [-0.008, 0.006, 0.029]
  # What the gyro sends each frame. false: the rate at the frame's last physics step, a sample;
  # the servos step to a new target each frame, so a turn driven by the joints is fastest early
  # in the frame and the sample reads it 11-12 % short (docs/walk.md, "Odometry"). true: the mean
  # over the frame's steps, what an IMU's low-pass filter would give (an estimate: no public
  # figure for the NAO V6 IMU's filter was found; rUNSWift scales the real gyro's yaw by 1.05).
  # Kept false: every kick figure was measured with it; the odometry's are shown with both.
  gyro_frame_mean: false
