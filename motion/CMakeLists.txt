# The tick and what it plays (naokick::motion): the state machine, joint paths, the sit-down,
# the stance balance and sag compensation, and the safety filter last in every tick.
add_library(naokick_motion
  src/motion_config.cpp
  src/safety_filter.cpp
  src/joint_motion.cpp
  src/joint_path.cpp
  src/sit_down_path.cpp
  src/motion_module.cpp
  src/motion_module_safety.cpp
  src/plausibility.cpp
  src/robot_limits.cpp
  src/fall_detector.cpp
  src/safety_config.cpp
  src/latency_histogram.cpp
  src/sag_compensation.cpp
  src/stance_balance.cpp
)
add_library(naokick::motion ALIAS naokick_motion)
target_include_directories(naokick_motion PUBLIC include)
target_link_libraries(naokick_motion PUBLIC naokick::model PRIVATE fmt::fmt)
