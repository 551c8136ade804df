# fakelola: a stand-in for the robot's LoLA socket server. The library knows lola/, config/ and
# model/ only, never motion/ or kick/: it plays the robot, not the module.
add_library(naokick_fakelola
  src/sitting_pose.cpp
  src/joint_command.cpp
  src/command_delay.cpp
  src/echo_body.cpp
  src/chest_presses.cpp
  src/reply_outcome.cpp
  src/reply_stream.cpp
  src/reply_accounting.cpp
  src/summary.cpp
  src/report.cpp
  src/echo_source.cpp
  src/replay_source.cpp
  src/server.cpp
  src/ball_track.cpp
  src/fault_spec.cpp
  src/frame_edit.cpp
  src/fault_plan.cpp
)
add_library(naokick::fakelola ALIAS naokick_fakelola)
target_include_directories(naokick_fakelola PUBLIC include)
target_link_libraries(naokick_fakelola
  PUBLIC naokick::lola naokick::config naokick::model nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE Boost::headers spdlog::spdlog fmt::fmt)

# --sim: the MuJoCo body (fakelola/physics).
add_subdirectory(physics)
# --camera-image: the body's camera rendered (fakelola/camera).
add_subdirectory(camera)

add_executable(fakelola app/main.cpp app/options.cpp)
target_link_libraries(fakelola PRIVATE naokick::fakelola naokick::physics naokick::sim_camera CLI11::CLI11
                      spdlog::spdlog)
