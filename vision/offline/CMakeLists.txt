# What the robot binary does not link: the synthetic scene renderer, checkerboard calibration
# (the calibrated-pinhole baseline), the DMS datasets and their evaluation. For the tools and
# the tests, off the robot.
add_library(naokick_vision_offline
  src/scene_renderer.cpp
  src/checkerboard_calibration.cpp
  src/dms_dataset.cpp
  src/dms_evaluation.cpp
)
add_library(naokick::vision_offline ALIAS naokick_vision_offline)
target_include_directories(naokick_vision_offline PUBLIC include)
target_link_libraries(naokick_vision_offline
  PUBLIC naokick::vision naokick::model
  PRIVATE fmt::fmt)
