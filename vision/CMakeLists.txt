# Issue 5 (first part): the camera model, ground ↔ pixel projection, the synthetic scene
# renderer (for tools and tests) and the red-ball detector. Over config/camera.yaml.
add_library(naokick_vision
  src/camera_model.cpp
  src/projection.cpp
  src/scene_renderer.cpp
  src/ball_detector.cpp
  src/goal_post_detector.cpp
  src/checkerboard_calibration.cpp
  src/dms_dataset.cpp
  src/dms_evaluation.cpp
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
  PUBLIC naokick::motion naokick::config Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_videoio opencv_imgcodecs naokick::dms
  PRIVATE fmt::fmt)
