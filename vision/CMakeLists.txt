# Image files (naokick::image_io): PNG and JPEG through libpng and libjpeg, PPM/PGM and BMP by
# hand. Not OpenCV's imgcodecs: its dependency tree (GDAL, OpenEXR, GDCM, ...) was most of the
# robot's bundle (docs/bundle.md).
add_library(naokick_image_io src/image_io.cpp)
add_library(naokick::image_io ALIAS naokick_image_io)
target_include_directories(naokick_image_io PUBLIC include)
target_link_libraries(naokick_image_io PUBLIC opencv_core PRIVATE PNG::PNG JPEG::JPEG fmt::fmt)

# The robot's vision (naokick::vision): the camera model and the ground ↔ pixel projection, the
# camera sources (V4L2 through the kernel's ioctls, image files) and their supervisor, the ball
# and goal-post detectors, the DMS config and placer, and the lock-free mailbox. OpenCV's core,
# imgproc and calib3d (undistortion) only, no videoio or imgcodecs; the offline parts are in
# offline/, the network in dms/.
add_library(naokick_vision
  src/camera_model.cpp
  src/projection.cpp
  src/yuyv.cpp
  src/ball_detector.cpp
  src/goal_post_detector.cpp
  src/dms_config.cpp
  src/dms_placer.cpp
  src/perception.cpp
  src/frame_health.cpp
  src/camera_supervisor.cpp
  src/capture_settings.cpp
  src/v4l2_source.cpp
  src/image_file_source.cpp
)
add_library(naokick::vision ALIAS naokick_vision)
target_include_directories(naokick_vision PUBLIC include)
target_link_libraries(naokick_vision
  PUBLIC naokick::model naokick::config naokick::dms naokick::image_io Eigen3::Eigen opencv_core
         opencv_imgproc opencv_calib3d
  PRIVATE fmt::fmt)
