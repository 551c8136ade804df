# naokick, the executable: a naokick_app library (the config loaded once, the command line, the
# run loop with the tick's error boundary, --auto's vision and planning thread, the real-time
# set-up, the event log) that the tests link, and a small main.
add_library(naokick_app
  src/naokick_config.cpp
  src/realtime_config.cpp
  src/command_line.cpp
  src/session.cpp
  src/run_loop.cpp
  src/auto_kick.cpp
  src/approach.cpp
  src/walk_steering.cpp
  src/camera_setup.cpp
  src/kick_setup.cpp
  src/realtime_setup.cpp
  src/event_log.cpp
)
add_library(naokick::app ALIAS naokick_app)
target_include_directories(naokick_app PUBLIC include)
target_link_libraries(naokick_app
  PUBLIC naokick::motion naokick::kick naokick::walk naokick::vision nlohmann_json::nlohmann_json
         Boost::headers Threads::Threads
  PRIVATE CLI11::CLI11 spdlog::spdlog fmt::fmt)

add_executable(naokick main.cpp)
target_link_libraries(naokick PRIVATE naokick::app spdlog::spdlog)
