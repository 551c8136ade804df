# NAO v6 robot model for naokick's kinematics: link offsets, joint axes, masses and centres of
# mass, the sole outline, the stand posture and the foot's front. SI units: m, kg, rad. Joint limits are NOT here: they
# live in joints.yaml (one place). Sources: ../shared/nao-v6-facts.md §2–§3 (Aldebaran 2.8
# "links"/"masses" pages, B-Human robotDimensions.cfg and massCalibration.cfg, NaoTH NaoInfo).
# Every field is required; a missing or malformed one stops start-up with its key path named.

links:
  hip_offset_y_m: 0.050      # hips at (0, ±0.050, −0.085) in the torso frame
  hip_offset_z_m: 0.085
  thigh_length_m: 0.100      # hip to knee
  tibia_length_m: 0.1029     # knee to ankle
  foot_height_m: 0.04519     # ankle-roll axis to the sole (the V5 URDF's 45.11 mm is older)
  neck_offset_z_m: 0.1265    # torso to the HeadYaw axis
  # Arms: Aldebaran 2.8 NAO "links" page (not in the facts sheet; identical for V5 and V6).
  shoulder_offset_y_m: 0.098
  shoulder_offset_z_m: 0.100
  upper_arm_length_m: 0.105  # shoulder to elbow, along x
  elbow_offset_y_m: 0.015    # shoulder to elbow, along y (outward)
  lower_arm_length_m: 0.05595  # elbow to wrist
  hand_offset_x_m: 0.05775   # wrist to the hand's reference point
  hand_offset_z_m: 0.01231

# From the HeadPitch frame. Camera frame: x along the optical axis, y left, z up.
cameras:
  top:
    x_m: 0.05871
    z_m: 0.06364
    pitch_down_rad: 0.0209440   # 1.2°
  bottom:
    x_m: 0.05071
    z_m: 0.01774
    pitch_down_rad: 0.6928957   # 39.7°

# Unit vectors in the torso frame at zero pose (normalised on load). The analytic leg IK is
# derived for exactly these axes: the loader refuses any other. Roll = x, pitch = y, yaw = z.
axes:
  LHipYawPitch: [0.0, 0.7071, -0.7071]
  RHipYawPitch: [0.0, 0.7071, 0.7071]   # driven by the same motor (LHipYawPitch, index 7)
  HipRoll: [1.0, 0.0, 0.0]
  HipPitch: [0.0, 1.0, 0.0]
  KneePitch: [0.0, 1.0, 0.0]
  AnklePitch: [0.0, 1.0, 0.0]
  AnkleRoll: [1.0, 0.0, 0.0]
  HeadYaw: [0.0, 0.0, 1.0]
  HeadPitch: [0.0, 1.0, 0.0]
  ShoulderPitch: [0.0, 1.0, 0.0]
  ShoulderRoll: [0.0, 0.0, 1.0]
  ElbowYaw: [1.0, 0.0, 0.0]
  ElbowRoll: [0.0, 0.0, 1.0]
  WristYaw: [1.0, 0.0, 0.0]

# Each link's mass (kg) and centre of mass (m) in its joint's frame at zero pose. Arms and legs
# are given for the LEFT side; the right side is the mirror image (y negated). facts §3 lists
# g and mm: 1049.6 g → 1.0496 kg, −4.13 mm → −0.00413 m.
# inertia_kgm2: the link's inertia tensor about its CoM in the same frame, [ixx, ixy, ixz, iyy,
# iyz, izz] (kg·m²), from the NAO V5 URDF of ros-naoqi/nao_robot (BSD):
# nao_description/urdf/naoV50_generated_urdf/nao.urdf, the left links (LPelvis … l_ankle,
# LShoulder … l_wrist, torso, Neck), whose masses and CoMs are these. The right side is
# mirrored (xy, yz negated); the URDF's own right links differ a little from a mirror (RBicep's
# ixy most). The head has none: the V5 URDF's head (605 g) is not the V6's (659 g), so the
# physics body estimates a box for it (docs/physics.md).
masses:
  torso:    {mass_kg: 1.0496,  com_m: [-0.00413, 0.0, 0.04342],   # in the torso frame
             inertia_kgm2: [3.08361e-03, 1.43116e-05, -3.30211e-05, 2.88350e-03, -2.70793e-05, 1.59240e-03]}
  neck:     {mass_kg: 0.07842, com_m: [-0.00001, 0.0, -0.02742],  # HeadYaw
             inertia_kgm2: [1.60324e-05, 1.57e-09, 3.16276e-09, 1.70394e-05, -5.295e-08, 5.53372e-06]}
  head:     {mass_kg: 0.65937, com_m: [0.00109, 0.00146, 0.05719]} # HeadPitch
  shoulder: {mass_kg: 0.09304, com_m: [-0.00165, -0.02663, 0.00014],  # ShoulderPitch
             inertia_kgm2: [1.83025e-05, 2.06011e-06, 1.88776e-09, 1.39005e-05, -3.66592e-07, 2.01862e-05]}
  biceps:   {mass_kg: 0.15777, com_m: [0.02455, 0.00563, 0.0033],     # ShoulderRoll
             inertia_kgm2: [8.71810e-05, -2.53381e-05, -1.42130e-05, 2.74712e-04, 4.71439e-07, 2.41812e-04]}
  elbow:    {mass_kg: 0.06483, com_m: [-0.02744, 0.0, -0.00014],      # ElbowYaw
             inertia_kgm2: [5.59588e-06, 4.21e-09, 2.92241e-07, 2.66179e-05, -1.84e-09, 2.76294e-05]}
  forearm:  {mass_kg: 0.07761, com_m: [0.02556, 0.00281, 0.00076],    # ElbowRoll
             inertia_kgm2: [2.46746e-05, 3.23152e-06, 1.58221e-06, 3.83837e-05, 1.39194e-07, 3.59708e-05]}
  hand:     {mass_kg: 0.18533, com_m: [0.03434, -0.00088, 0.00308],   # WristYaw (wrist + hand)
             inertia_kgm2: [6.86477e-05, 1.15465e-07, -2.87254e-06, 1.35756e-04, 2.67539e-06, 1.33228e-04]}
  pelvis:   {mass_kg: 0.06981, com_m: [-0.00781, -0.01114, 0.02661],  # HipYawPitch
             inertia_kgm2: [2.34070e-05, 1.07922e-06, -1.76003e-06, 4.76355e-05, 2.76058e-06, 4.97021e-05]}
  hip:      {mass_kg: 0.14053, com_m: [-0.01549, 0.00029, -0.00515],  # HipRoll
             inertia_kgm2: [2.38445e-05, -6.53605e-07, 7.12893e-06, 6.08246e-05, -2.14072e-07, 5.43691e-05]}
  thigh:    {mass_kg: 0.38968, com_m: [0.00138, 0.00221, -0.05373],   # HipPitch
             inertia_kgm2: [5.09844e-04, 2.11296e-06, 5.64129e-05, 4.65358e-04, -7.91029e-06, 3.01098e-04]}
  tibia:    {mass_kg: 0.30142, com_m: [0.00453, 0.00225, -0.04936],   # KneePitch
             inertia_kgm2: [4.46171e-04, 3.70584e-06, -3.09008e-05, 3.88084e-04, 6.01953e-06, 1.85516e-04]}
  ankle:    {mass_kg: 0.13416, com_m: [0.00045, 0.00029, 0.00685],    # AnklePitch
             inertia_kgm2: [3.22034e-05, -8.83212e-09, 4.27549e-06, 6.79430e-05, 2.84849e-07, 5.48269e-05]}
  foot:     {mass_kg: 0.17184, com_m: [0.02542, 0.0033, -0.03239],    # AnkleRoll
             inertia_kgm2: [8.72911e-05, 8.71925e-06, -2.10563e-06, 3.53024e-04, 3.73459e-07, 4.12846e-04]}

# The sole as a rectangle in the sole frame (origin on the sole, below the ankle-roll axis;
# x forward, y left). B-Human robotDimensions.cfg via facts §2: front 114, back 48, inner 38,
# outer 48 mm. (kick-feasibility.md rounded this to x −0.050…+0.110; we use the source values.)
sole:
  front_m: 0.114
  back_m: 0.048
  inner_m: 0.038   # towards the other foot
  outer_m: 0.048

# The feet's force sensors (LoLA `FSR`, kg each), the LEFT foot's in its sole frame, in LoLA's
# order FrontLeft, FrontRight, RearLeft, RearRight; the right foot is the mirror image (y → −y).
# B-Human and NaoTH via facts §2. The balance reads the centre of pressure from them.
fsr:
  left_foot_xy_m: [[0.07025, 0.0299], [0.07025, -0.0231], [-0.03025, 0.0299], [-0.02965, -0.0191]]


# The joint motors (naokick::model::Motors): per motor class, the stall torque at the joint (the
# motor's stall torque × the gear ratio, gear efficiency not counted) and the rotor's inertia
# reflected through the gear. With joints.yaml's no-load speeds they give the torque–speed line
# stall × (1 − |ω|/ω₀) the kick planner checks the swing against; the physics body's servos use
# the same figures. Motors and ratios: Aldebaran documentation, "H25 motors V3.2/V3.3" (RE-Max 24:
# 8000 rpm, stall 59.5 mN·m; RE-Max 17: 11 900 rpm, 15.1 mN·m; legs type A 201.3, type B 130.85;
# arms and head 150.27 / 173.22). 8000 rpm / 201.3 = 4.16 rad/s and / 130.85 = 6.40 rad/s are
# exactly the V6 no-load speeds of joints.yaml. The reflected inertias are ESTIMATES (a rotor of
# ≈ 1e-7 kg·m² × ratio²).
motors:
  leg_a:  {stall_torque_nm: 11.98, reflected_inertia_kgm2: 0.0041}  # HipYawPitch, HipRoll, AnkleRoll
  leg_b:  {stall_torque_nm: 7.79,  reflected_inertia_kgm2: 0.0017}  # HipPitch, KneePitch, AnklePitch
  arm_a:  {stall_torque_nm: 2.27,  reflected_inertia_kgm2: 0.0005}  # HeadYaw, ShoulderPitch, ElbowYaw
  arm_b:  {stall_torque_nm: 2.61,  reflected_inertia_kgm2: 0.0006}  # HeadPitch, ShoulderRoll, ElbowRoll
  wrist:  {stall_torque_nm: 0.40,  reflected_inertia_kgm2: 0.0001}  # WristYaw, Hand (not used by a kick)

# The stand, in readable numbers; standPosture() turns them into leg joint angles by IK.
stand:
  hip_height_m: 0.220        # hip-joint centres above the ground
  feet_apart_m: 0.100        # sole centre lines apart = hip width: legs vertical seen from the front
  torso_pitch_rad: 0.0       # upright
  com_forward_m: 0.0         # CoM ground point ahead of the centre of the feet (0 = over it)
  # The stand's head, arms and hands. The legs are not listed: they are computed by leg IK at
  # start-up from the numbers above (hip height, feet apart, torso pitch, CoM over the centre of
  # the feet), with the arms and head below taken into the CoM.
  upper_body_rad:
    HeadYaw: 0.0
    HeadPitch: 0.0
    LShoulderPitch: 1.50
    LShoulderRoll: 0.15
    LElbowYaw: -1.20
    LElbowRoll: -0.50
    LWristYaw: 0.0
    RShoulderPitch: 1.50
    RShoulderRoll: -0.15
    RElbowYaw: 1.20
    RElbowRoll: 0.50
    RWristYaw: 0.0
    LHand: 0.0
    RHand: 0.0

foot_front:
  # The front contour x = f(y) is fitted by least squares to these points; degree of f:
  degree: 4
  # Points [x_m, y_m] in the RIGHT foot's sole frame (the left foot is the mirror, y → −y).
  # Sampled from the paper's fit (8), which is written in {R} for the standing right foot
  # (sole origin at y_R = −0.05): x = f(y_R), y = y_R + 0.05, y_R from −0.085 to −0.015 (Fig. 5's
  # range; the tip is at y_R ≈ −0.05, the inner side is y > 0 here). Replace with measured points
  # when a foot is measured; the fit and the kick's contact solve only use this range.
  points_in_right_sole_m:
    - [0.0781870626, -0.0350]   # y_R = -0.0850
    - [0.0827351067, -0.0325]   # y_R = -0.0825
    - [0.0865642240, -0.0300]   # y_R = -0.0800
    - [0.0897625855, -0.0275]   # y_R = -0.0775
    - [0.0924113086, -0.0250]   # y_R = -0.0750
    - [0.0945844572, -0.0225]   # y_R = -0.0725
    - [0.0963490415, -0.0200]   # y_R = -0.0700
    - [0.0977650181, -0.0175]   # y_R = -0.0675
    - [0.0988852901, -0.0150]   # y_R = -0.0650
    - [0.0997557068, -0.0125]   # y_R = -0.0625
    - [0.1004150640, -0.0100]   # y_R = -0.0600
    - [0.1008951039, -0.0075]   # y_R = -0.0575
    - [0.1012205151, -0.0050]   # y_R = -0.0550
    - [0.1014089325, -0.0025]   # y_R = -0.0525
    - [0.1014709375, +0.0000]   # y_R = -0.0500
    - [0.1014100578, +0.0025]   # y_R = -0.0475
    - [0.1012227676, +0.0050]   # y_R = -0.0450
    - [0.1008984873, +0.0075]   # y_R = -0.0425
    - [0.1004195840, +0.0100]   # y_R = -0.0400
    - [0.0997613708, +0.0125]   # y_R = -0.0375
    - [0.0988921076, +0.0150]   # y_R = -0.0350
    - [0.0977730003, +0.0175]   # y_R = -0.0325
    - [0.0963582015, +0.0200]   # y_R = -0.0300
    - [0.0945948100, +0.0225]   # y_R = -0.0275
    - [0.0924228711, +0.0250]   # y_R = -0.0250
    - [0.0897753764, +0.0275]   # y_R = -0.0225
    - [0.0865782640, +0.0300]   # y_R = -0.0200
    - [0.0827504183, +0.0325]   # y_R = -0.0175
    - [0.0782036701, +0.0350]   # y_R = -0.0150
