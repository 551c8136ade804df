# The walk (walk/, docs/walk.md): the gait's timing and sizes, the ZMP preview's weights, and
# the speeds a walk may be asked for. SI units: m, s, rad. Every field is required; a missing or
# malformed one stops start-up with its key path named. These are a first gait's settings,
# chosen for the model's reach and the joints' speeds (naokick-tool plan-walk reports both),
# not yet tuned on a body.

gait:
  step_s: 0.30              # one step; B-Human's and rUNSWift's NAO walks step at 0.25 s
  double_support_s: 0.06    # both feet down at the start of each step, the ZMP moving over
  step_height_m: 0.015      # the swing sole's lift at mid-step
  start_s: 0.60             # before the first step: the CoM onto the first support foot
  end_s: 0.60               # after the last step: the ZMP back between the feet
  settle_s: 0.60            # then held while the CoM comes to rest (the trajectory ends on the stand)
  # The tick's stance balance (motion.yaml balance: the IMU fed back into the support leg, tuned
  # for the kick) while walking. In the physics body (docs/walk.md, simulated): off, the soak
  # (scripts/walk-soak --seeds 1-10 --walk-for 600 --share 0.8) fell once in 10 runs instead of
  # 8 times and turning at 1.05 rad/s held; but after an approach's walks the kick's foot met the
  # ball 5 times in 10 instead of 10 (scripts/approach-experiment --camera), and sim.approach's
  # ball was missed. On until the approach is understood without it.
  stance_balance: true

zmp_preview:
  # Kajita's preview control of the cart-table model (walk/zmp_preview.hpp).
  horizon_s: 1.2            # how far ahead the reference is seen
  tracking_weight: 1.0      # on the ZMP's error, per m²
  jerk_weight: 1.0e-6       # on the CoM's jerk, per (m/s³)²

limits:
  # What a request may ask for; together inside the ellipse of these (a request at 100 % of one
  # asks for nothing of the others).
  forward_mps: 0.15
  backward_mps: 0.15
  sideways_mps: 0.10
  turn_rad_per_s: 0.75      # 43°/s; 1.05 (60°/s) held 20 s only with stance_balance off (docs/walk.md)
  acceleration_mps2: 0.20
  turn_acceleration_rad_per_s2: 1.0
  longest_walk_s: 12.0      # the trajectory holds 18 s with the start, the end and the settle
