# The KMGS planning geometry (the paper's §III): θ, the ball contact point, the foot contour and
# its contact point, the two cubic segments. Pure functions over config/kick.yaml.
add_library(naokick_kick
  src/kick_geometry.cpp
  src/foot_contour.cpp
  src/foot_contact.cpp
  src/cubic_segments.cpp
  src/kick_config.cpp
  src/plan_geometry.cpp
  src/sole_clearance.cpp
  src/ball_clearance.cpp
  src/whole_body_kick.cpp
  src/kick_search.cpp
)
add_library(naokick::kick ALIAS naokick_kick)
target_include_directories(naokick_kick PUBLIC include)
target_link_libraries(naokick_kick PUBLIC naokick::motion Eigen3::Eigen PRIVATE fmt::fmt)
