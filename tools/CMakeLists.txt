# naokick-tool: command-line access to the model (fk, ik, com), kick planning, the DMS and the
# jitter suite and the kick experiments in the simulator, for people and scripts.
add_executable(naokick-tool
  naokick_tool/main.cpp
  naokick_tool/number_list.cpp
  naokick_tool/kinematics_commands.cpp
  naokick_tool/kick_commands.cpp
  naokick_tool/path_plot.cpp
  naokick_tool/dms_commands.cpp
  naokick_tool/dms_plots.cpp
  naokick_tool/render_command.cpp
  naokick_tool/jitter_command.cpp
  naokick_tool/jitter_run.cpp
  naokick_tool/jitter_process.cpp
  naokick_tool/jitter_load.cpp
  naokick_tool/jitter_cyclictest.cpp
  naokick_tool/jitter_distribution.cpp
  naokick_tool/jitter_report.cpp
  naokick_tool/jitter_plot.cpp
  naokick_tool/plot_canvas.cpp
  naokick_tool/experiment_stats.cpp
  naokick_tool/experiment_trial.cpp
  naokick_tool/experiment_dms.cpp
  naokick_tool/experiment_sweep.cpp
  naokick_tool/experiment_report.cpp
  naokick_tool/experiment_plot.cpp
  naokick_tool/experiment_command.cpp
)
target_link_libraries(naokick-tool PRIVATE naokick::motion naokick::kick naokick::vision naokick::fakelola CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Threads::Threads ${OpenCV_LIBS})
