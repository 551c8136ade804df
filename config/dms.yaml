# The DMS networks (paper §II-B): pixel of an object in one camera image → its ground point
# (x_R, y_R) in {R}. Their data are SYNTHETIC (the camera model in camera.yaml, its distortion
# assumed; no robot here): see docs/dms.md. Weights are made with
#   scripts/dms-train-all          (dataset → train → evaluate for every network below)
# and loaded by naokick at start-up. A network's input is {I} (x_I, y_I) in px — origin at the
# middle of the image's bottom edge, x up, y left — and, for the head-pose networks, head yaw
# and pitch in rad.
networks:
  # The paper's network: the ball near the feet in the bottom camera at α = 0°, β = 25°.
  bottom:
    camera: bottom
    point_height_m: 0.0325   # the ball centre (radius 32.5 mm)
    head_yaw_deg: 0
    head_pitch_deg: 25
    max_distance_m: 1.5
    margin_px: 0
    pixel_noise_px: 0.1      # modelled detector error, σ per axis (measured: mean 0.06 px)
    layers: [2, 4, 8, 4, 2]
    weights: dms/bottom.yaml
    dataset: {train: 425, test: 20, eval: 2000, seed: 11}
    training: {optimizer: adam, learning_rate: 0.003, iterations: 100000, seed: 1}
  # Beyond the paper: the same data, a wider network (the paper's 98 parameters are too few
  # for the kick's millimetres: docs/dms.md). The robot places the ball with this one.
  bottom_wide:
    camera: bottom
    point_height_m: 0.0325
    head_yaw_deg: 0
    head_pitch_deg: 25
    max_distance_m: 1.5
    margin_px: 0
    pixel_noise_px: 0.1
    layers: [2, 16, 16, 16, 2]
    weights: dms/bottom_wide.yaml
    dataset: {train: 425, test: 20, eval: 2000, seed: 11}
    training: {optimizer: adam, learning_rate: 0.003, iterations: 100000, seed: 1}
  # The target (goal-post bases on the ground) far away in the top camera at the same pose.
  top:
    camera: top
    point_height_m: 0.0
    head_yaw_deg: 0
    head_pitch_deg: 25
    max_distance_m: 6.0
    margin_px: 0
    pixel_noise_px: 0.3      # post bases are found less precisely than ball centres
    layers: [2, 4, 8, 4, 2]
    weights: dms/top.yaml
    dataset: {train: 425, test: 20, eval: 2000, seed: 21}
    training: {optimizer: adam, learning_rate: 0.003, iterations: 100000, seed: 1}
  # Beyond the paper: the target with a wider network; the robot places targets with this one.
  top_wide:
    camera: top
    point_height_m: 0.0
    head_yaw_deg: 0
    head_pitch_deg: 25
    max_distance_m: 6.0
    margin_px: 0
    pixel_noise_px: 0.3
    layers: [2, 16, 16, 16, 2]
    weights: dms/top_wide.yaml
    dataset: {train: 4000, test: 20, eval: 2000, seed: 21}
    training: {optimizer: adam, learning_rate: 0.003, iterations: 100000, seed: 1}
  # Beyond the paper: head yaw and pitch as inputs, over the head's working range.
  bottom_head:
    camera: bottom
    point_height_m: 0.0325
    head_yaw_range_deg: [-30, 30]
    head_pitch_range_deg: [5, 29]
    max_distance_m: 1.5
    margin_px: 0
    pixel_noise_px: 0.1
    layers: [4, 16, 16, 16, 2]
    weights: dms/bottom_head.yaml
    dataset: {train: 4000, test: 20, eval: 2000, seed: 31}
    training: {optimizer: adam, learning_rate: 0.003, iterations: 30000, seed: 1}

# Which networks place what on the robot: the first that fits the camera and the head pose.
use:
  ball: [bottom_wide, bottom_head]
  target: [top_wide, top]
  fixed_pose_tolerance_deg: 0.5
