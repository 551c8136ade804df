# The kick (the paper's KMGS, §III) for naokick: ball, contact height, the naive plan's via points
# and timing, the goal-target rule, and placeholders for the whole-body kick. SI units: m, s.
# Every field is required; a missing or malformed one stops start-up with its key path named.
# Frames: {R} on the ground midway between the sole origins, x forward, y left, z up; a sole
# frame has its origin on the sole straight below the ankle, x forward, y left, z up.

ball:
  radius_m: 0.0325            # Table I
  # The ball model a pass (--kick-distance) is planned with: the ball leaves the foot at
  # launch_speed_per_contact_speed × the planned contact speed and stops after v² / (2 a).
  # The deceleration is B-Human's for the SPL ball on carpet (see physics.yaml, which uses the
  # same figure); the launch ratio is a calibration, measured in the physics body with the
  # servo lead (docs/kick.md #kick-strength): a 1.0 m pass stopped at 1.33 m mean at 1.05, 0.91 m
  # at 1.15, 0.81 m at 1.28. On a robot, measure both on the team's carpet.
  rolling_deceleration_mps2: 0.30
  launch_speed_per_contact_speed: 1.15

contact:
  # Height above the sole at which the contour meets the ball. The ball is met at its equator
  # (p_Bc has z = p_Boz = r_B), so this is r_B − 0.010: the sole then passes 10 mm above the
  # ground at contact instead of scraping it (the cubics dip ~0.3 mm below p_Bc after contact).
  height_above_sole_m: 0.0225

kick_path:
  # p_Rc,0 and p_Rc,f relative to p_Bc in the vertical plane of K: [along K, up], m.
  # Retraction 0.05 and follow-through 0.04 as in kick-feasibility.md; lifting the retraction
  # point shortens the hip-to-ankle distance there, the small end lift keeps the sole clear.
  start_offset_along_k_up_m: [-0.05, 0.02]
  end_offset_along_k_up_m: [0.04, 0.01]
  # t_k (p_Rc,0 → contact) and t_f (contact → p_Rc,f), 7 ticks each. With the swing sole
  # pitching along the path and the arms counter-swinging (both searched, docs/kick.md) and the
  # ZMP and the support foot's yaw moment judged (balance below), the plan meets the ball at
  # ≈ 0.81 m/s (Table II). Faster is not faster in the physics body: at 6 ticks (0.94 m/s
  # planned) the ball left at the same 0.78 m/s, 2.75° off θ: the servos near their no-load speed
  # have little torque left (physics.yaml) and the foot lags its path (docs/kick.md).
  to_contact_s: 0.084
  after_contact_s: 0.084
  # A kick refused at that speed is planned again at these (t_k = t_f, in turn): the fastest
  # kick the requirements hold. 0.156 s is the kick before the ZMP was judged (0.45 m/s).
  slower_phases_s: [0.108, 0.156]

goal:
  # The paper kicks with the right leg to the goal's left side (and mirrored). The target is the
  # post moved toward the other post by this fraction of the goal's width: 0.25 aims a quarter
  # of the way in, inside the post with room for the kick's error, at any goal width.
  target_inset_fraction: 0.25

phases:
  # For the whole-body kick (kick/src/whole_body_kick.cpp, docs/kick.md); return lasts as long
  # as incline. 0.6 / 0.5 / 0.5 s: the kick takes 2.39 s (199 ticks) instead of 3.8 s and kicks
  # as straight in the physics body; a 0.3 s traction left the body swaying at the contact (the
  # foot's normal 2.3° off θ, docs/kick.md).
  incline_s: 0.6              # CoM over the support foot
  traction_s: 0.5             # swing foot back to p_Rc,0
  wrap_up_s: 0.5              # back to the stand

margins:
  # CoM ground point at least this far inside the support sole. At 0.010 the support foot of
  # the physics body rolled over its inner edge in single support (0.09 rad at the contact,
  # Table II: the hip-roll servo's sag and the swing's push ate the margin); at 0.020 it stays
  # flat (≤ 0.01 rad). docs/physics.md.
  com_margin_m: 0.020
  foot_clearance_m: 0.010     # swing sole away from the support foot, seen from above
  # In the kick phase (the fast sweep to the ball) the swing sole's lowest corner at least this
  # high; elsewhere in the swing ≥ 0. A servo's sag takes millimetres off a planned clearance
  # (seen in fakelola --sim). The Table II plan keeps 5.6 mm anyway; at 0.005 four more of the
  # paper's 32 experiment cases (with mirrors) are refused, so it stays 0 for now.
  ground_clearance_m: 0.0

balance:
  # Dynamic balance in single support (kick/src/zmp.cpp): the whole-body ZMP of the planned
  # motion (the 12 leg links and the upper body as point masses, accelerations from the planned
  # poses) at least this far inside the support sole at every tick. Static balance alone (the
  # CoM margin above) let a fast swing push the ZMP to the sole's edge.
  zmp_margin_m: 0.010
  # The vertical (yaw) moment the swing puts on the support foot may use at most this friction
  # coefficient over the sole (an even pressure): an estimate, half the physics body's sole
  # friction (physics.yaml ground.friction 1.0), so that the foot does not turn on the carpet.
  support_yaw_friction: 0.5
