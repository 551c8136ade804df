add_library(naokick_motion
  src/motion_config.cpp
  src/safety_filter.cpp
  src/joint_motion.cpp
  src/joint_path.cpp
  src/sit_down_path.cpp
  src/motion_module.cpp
  src/latency_histogram.cpp
  src/sag_compensation.cpp
  src/stance_balance.cpp
  src/kinematics/robot_model.cpp
  src/kinematics/rotation.cpp
  src/kinematics/forward_kinematics.cpp
  src/kinematics/leg_ik.cpp
  src/kinematics/center_of_mass.cpp
  src/kinematics/support_polygon.cpp
  src/kinematics/stand_posture.cpp
)
add_library(naokick::motion ALIAS naokick_motion)
target_include_directories(naokick_motion PUBLIC include)
target_link_libraries(naokick_motion PUBLIC naokick::lola naokick::config Eigen3::Eigen PRIVATE fmt::fmt)

add_executable(naokick app/naokick_main.cpp app/event_log.cpp app/run_loop.cpp app/kick_setup.cpp app/auto_kick.cpp app/realtime_setup.cpp)
target_link_libraries(naokick PRIVATE naokick::motion naokick::kick naokick::vision CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
