# The kick (the paper's KMGS, §III) for naokick: ball, contact height, the naive plan's via points
# and timing, the goal-target rule, and placeholders for the whole-body kick. SI units: m, s.
# Every field is required; a missing or malformed one stops start-up with its key path named.
# Frames: {R} on the ground midway between the sole origins, x forward, y left, z up; a sole
# frame has its origin on the sole straight below the ankle, x forward, y left, z up.

ball:
  radius_m: 0.0325            # Table I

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
  # t_k (p_Rc,0 → contact) and t_f (contact → p_Rc,f). 0.15 s each, not the 0.10 s that gives
  # the fastest flat-foot kick (≈ 0.68 m/s at contact, kick-feasibility.md): in the physics body
  # the faster phase's push pitches the support foot onto an edge and turns it by ≈ 2.5° before
  # the contact, and the ball leaves off its planned direction. The slower phase, measured over
  # every paper setting (docs/experiments.md), hits 2x as many kicks within ±1.5° of θ; the
  # ball rolls about half as far (≈ 0.45 m/s at contact).
  to_contact_s: 0.15
  after_contact_s: 0.15

goal:
  # The paper kicks with the right leg to the goal's left side (and mirrored). The target is the
  # post moved toward the other post by this fraction of the goal's width: 0.25 aims a quarter
  # of the way in, inside the post with room for the kick's error, at any goal width.
  target_inset_fraction: 0.25

phases:
  # For the whole-body kick (kick/src/whole_body_kick.cpp, docs/kick.md). Unchanged by the
  # feasibility search: with them the joints stay under 100 % of their allowed speed in every
  # paper case that fits (the fastest joints are in the kick phase, not in these).
  incline_s: 1.0              # CoM over the support foot
  traction_s: 0.5             # swing foot back to p_Rc,0
  wrap_up_s: 1.0              # back to the stand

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
