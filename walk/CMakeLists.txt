# The walk: footsteps from a requested velocity, the CoM from the ZMP by preview control, and the
# whole walk planned from the model as one joint trajectory (through the analytic leg IK) that
# the tick plays. Pure functions over config/walk.yaml and model::Robot; knows nothing of the tick,
# but for the odometry, which the loop updates each tick from the measured frame.
add_library(naokick_walk
  src/walk_config.cpp
  src/footsteps.cpp
  src/zmp_preview.cpp
  src/walk_plan.cpp
  src/leg_odometry.cpp
  src/velocity_changes.cpp
)
add_library(naokick::walk ALIAS naokick_walk)
target_include_directories(naokick_walk PUBLIC include)
target_link_libraries(naokick_walk PUBLIC naokick::model nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
