# The robot's body as const data (naokick::model): the kinematic tree, FK, the analytic leg IK,
# the CoM, the support sole, joint limits, the foot's front contour, the stand posture's
# geometry, joint trajectories and the minimum-jerk blend. Knows lola/ and config/ only.
add_library(naokick_model
  src/robot.cpp
  src/robot_model.cpp
  src/joint_limits.cpp
  src/rotation.cpp
  src/forward_kinematics.cpp
  src/leg_ik.cpp
  src/center_of_mass.cpp
  src/support_polygon.cpp
  src/centre_of_pressure.cpp
  src/motors.cpp
  src/stand_posture.cpp
  src/foot_contour.cpp
  src/minimum_jerk.cpp
)
add_library(naokick::model ALIAS naokick_model)
target_include_directories(naokick_model PUBLIC include)
target_link_libraries(naokick_model PUBLIC naokick::lola naokick::config Eigen3::Eigen PRIVATE fmt::fmt)
