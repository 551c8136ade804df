# fakelola --sim --camera-image F: the physics body's bottom camera, rendered from the body's true
# pose and the ball's (vision/offline's renderer) and written as an image file that naokick's
# image-file camera source reads. It plays the robot's camera, not the module's vision.
add_library(naokick_sim_camera src/sim_camera.cpp)
add_library(naokick::sim_camera ALIAS naokick_sim_camera)
target_include_directories(naokick_sim_camera PUBLIC include)
target_link_libraries(naokick_sim_camera
  PUBLIC naokick::physics naokick::vision_offline naokick::vision naokick::model
  PRIVATE fmt::fmt)
