# The KMGS planning geometry (the paper's §III): θ, the ball contact point, the foot contour and
# its contact point, the two cubic segments, and the whole-body kick planned from the model.
# Pure functions over config/kick.yaml and model::Robot; knows nothing of the tick.
add_library(naokick_kick
  src/kick_geometry.cpp
  src/foot_contact.cpp
  src/cubic_segments.cpp
  src/kick_config.cpp
  src/plan_geometry.cpp
  src/sole_clearance.cpp
  src/ball_clearance.cpp
  src/zmp.cpp
  src/swing_torque.cpp
  src/servo_lead.cpp
  src/kick_judge.cpp
  src/whole_body_kick.cpp
  src/kick_search.cpp
  src/warm_start_table.cpp
  src/plan_summary.cpp
)
add_library(naokick::kick ALIAS naokick_kick)
target_include_directories(naokick_kick PUBLIC include)
target_link_libraries(naokick_kick PUBLIC naokick::model nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
