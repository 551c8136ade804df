# The DMS network (the paper's §II-B): a small MLP from pixel coordinates to ground coordinates,
# its training (gradient descent as in the paper, Adam beside it) and its YAML weight files.
add_library(naokick_dms
  src/mlp.cpp
  src/training.cpp
  src/mlp_io.cpp
)
add_library(naokick::dms ALIAS naokick_dms)
target_include_directories(naokick_dms PUBLIC include)
target_link_libraries(naokick_dms PUBLIC Eigen3::Eigen yaml-cpp naokick::config PRIVATE fmt::fmt)
