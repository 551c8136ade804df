# The NAO v6 cameras (OV5640, YUYV 4:2:2 at 640×480) for naokick's vision.
#
# Intrinsics are COMPUTED from the field of view, not calibrated: f = (pixels / 2) / tan(fov / 2),
# so fx = 320 / tan(28.15°) ≈ 597.9 px and fy = 240 / tan(21.85°) ≈ 598.4 px at 640×480
# (56.3° × 43.7°, Aldebaran's OV5640 page). The principal point defaults to the image centre in
# OpenCV's pixel-centre convention, (cx, cy) = ((w − 1)/2, (h − 1)/2) = (319.5, 239.5); set cx
# and cy here to override with a calibration.
#
# Distortion is OpenCV's radial/tangential model (k1, k2, p1, p2, k3). The NAO's is NOT
# published (SPL teams use a plain pinhole): the values below are ASSUMED — a plausible mild
# barrel distortion, monotonic over the whole image — so that the pinhole baseline has a
# realistic, known error for the DMS experiments. Replace them with a calibration of the robot.
image:
  width: 640
  height: 480

top:
  horizontal_fov_deg: 56.3
  vertical_fov_deg: 43.7
  distortion:  # ASSUMED
    k1: -0.08
    k2: 0.02
    p1: 0.0
    p2: 0.0
    k3: 0.0

bottom:
  horizontal_fov_deg: 56.3
  vertical_fov_deg: 43.7
  distortion:  # ASSUMED
    k1: -0.08
    k2: 0.02
    p1: 0.0
    p2: 0.0
    k3: 0.0

# The red-ball detector: HSV thresholds after cv::cvtColor(COLOR_YUV2BGR_YUYV) and
# COLOR_BGR2HSV (H in [0, 180), S and V in [0, 255]), then the largest blob's shape check.
ball_detector:
  hue_low_max: 12       # red is H <= hue_low_max or H >= hue_high_min
  hue_high_min: 168
  saturation_min: 90
  value_min: 30
  min_area_px: 20
  min_fill_ratio: 0.6     # blob pixels / minimum enclosing circle (blobs off the border only)
  min_circularity: 0.6    # 4πA/P²
