# naokick-tool: command-line access to the model (fk, ik, com) for people and scripts.
add_executable(naokick-tool
  naokick_tool/main.cpp
  naokick_tool/number_list.cpp
  naokick_tool/kinematics_commands.cpp
  naokick_tool/kick_commands.cpp
  naokick_tool/path_plot.cpp
  naokick_tool/dms_commands.cpp
  naokick_tool/dms_plots.cpp
  naokick_tool/render_command.cpp
)
target_link_libraries(naokick-tool PRIVATE naokick::motion naokick::kick naokick::vision CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt ${OpenCV_LIBS})
