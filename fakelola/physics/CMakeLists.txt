# fakelola's physics body: the NAO v6 in MuJoCo behind the same LoLA socket (fakelola --sim).
# It plays the robot: it is built from model/ (the body, its limits and its foot's front: the
# same physical robot), never from the module's controller or planner.
add_library(naokick_physics
  src/physics_config.cpp
  src/servo.cpp
  src/nao_mjcf.cpp
  src/sim_body.cpp
  src/sim_scene.cpp
  src/sim_source.cpp
  src/push.cpp
  src/foot_slips.cpp
)
add_library(naokick::physics ALIAS naokick_physics)
target_include_directories(naokick_physics PUBLIC include)
target_link_libraries(naokick_physics
  PUBLIC naokick::fakelola naokick::model naokick::config Eigen3::Eigen
         nlohmann_json::nlohmann_json
  PRIVATE mujoco::mujoco fmt::fmt)
