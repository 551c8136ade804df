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

# Capture: the V4L2 device the vision thread reads (vision/src/v4l2_source.cpp) and when the
# camera supervisor calls it stalled or frozen and reopens it (vision/src/camera_supervisor.cpp).
# See docs/camera-sources.md.
capture:
  # Recent NAO v6 system images give the two cameras stable udev symlinks, /dev/video-top and
  # /dev/video-bottom; older images (and the NAO v5) have /dev/video0 (top) and /dev/video1
  # (bottom). The bottom camera sees the ball at kicking distance. NOT checked on a robot here:
  # see which names your image has with `ls -l /dev/video*`.
  device: /dev/video-bottom
  width: 640    # only 640×480 YUYV: the vision pipeline's frame
  height: 480
  fps: 30
  read_timeout_s: 1          # a stalled camera fails read() after this (whole seconds, ≥ 1)
  stall_timeout_s: 1.0       # no new frame for this long: stalled, reopen
  frozen_frames: 30          # this many byte-identical frames in a row: frozen, reopen
  reopen_backoff_initial_s: 0.1  # the wait before a reopen doubles after each fault up to
  reopen_backoff_max_s: 2.0      # this, and starts over once frames are healthy again
  # Camera controls, each set only if present, in the driver's own units (see
  # `v4l2-ctl -d <device> --list-ctrls`); a control the device refuses is logged when it opens.
  controls:
    auto_focus: false
    # auto_exposure: 0             # V4L2 exposure_auto menu: 0 auto, 1 manual (OV5640);
    #                              # UVC webcams use 3 for auto, 1 for manual
    # exposure: 100
    # gain: 32
    # auto_white_balance: true
    # white_balance_temperature: 4500
    # brightness: 0
    # contrast: 32
    # saturation: 64
    # hue: 0
    # sharpness: 0
