# naokick-tool: command-line access to the model (fk, ik, com), kick planning, the DMS, the
# jitter suite and the kick experiments in the simulator, for people and scripts. The large
# commands are libraries of their own, which the tests link.

# What the commands share: numbers from the command line, child processes, PNG plots
# (through naokick::image_io, not OpenCV's imgcodecs: naokick-tool is in the robot's bundle).
add_library(naokick_tool_common
  common/src/number_list.cpp
  common/src/cli_checks.cpp
  common/src/child_process.cpp
  common/src/plot_canvas.cpp
)
add_library(naokick::tool_common ALIAS naokick_tool_common)
target_include_directories(naokick_tool_common PUBLIC common/include)
target_link_libraries(naokick_tool_common
  PUBLIC nlohmann_json::nlohmann_json opencv_core opencv_imgproc CLI11::CLI11
  PRIVATE naokick::config naokick::image_io fmt::fmt)

# naokick-tool jitter: fakelola + naokick for N frames beside cyclictest, idle or loaded.
add_library(naokick_jitter
  jitter/src/jitter_command.cpp
  jitter/src/jitter_run.cpp
  jitter/src/jitter_load.cpp
  jitter/src/jitter_cyclictest.cpp
  jitter/src/jitter_distribution.cpp
  jitter/src/jitter_report.cpp
  jitter/src/jitter_plot.cpp
)
add_library(naokick::jitter ALIAS naokick_jitter)
target_include_directories(naokick_jitter PUBLIC jitter/include)
target_link_libraries(naokick_jitter
  PUBLIC naokick::tool_common naokick::lola CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt Threads::Threads)

# naokick-tool experiment: the paper's kick experiments in the physics body (docs/experiments.md).
add_library(naokick_experiment
  experiment/src/experiment_stats.cpp
  experiment/src/experiment_trial.cpp
  experiment/src/experiment_dms.cpp
  experiment/src/experiment_sweep.cpp
  experiment/src/experiment_report.cpp
  experiment/src/experiment_plot.cpp
  experiment/src/experiment_command.cpp
)
add_library(naokick::experiment ALIAS naokick_experiment)
target_include_directories(naokick_experiment PUBLIC experiment/include)
target_link_libraries(naokick_experiment
  PUBLIC naokick::tool_common naokick::kick naokick::vision naokick::vision_offline
         naokick::fakelola CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)

add_executable(naokick-tool
  naokick_tool/main.cpp
  naokick_tool/kinematics_commands.cpp
  naokick_tool/kick_commands.cpp
  naokick_tool/walk_commands.cpp
  naokick_tool/path_plot.cpp
  naokick_tool/dms_commands.cpp
  naokick_tool/dms_plots.cpp
  naokick_tool/render_command.cpp
)
target_link_libraries(naokick-tool PRIVATE naokick::jitter naokick::experiment naokick::motion
  naokick::kick naokick::walk naokick::vision naokick::vision_offline naokick::tool_common CLI11::CLI11
  nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
