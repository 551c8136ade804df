# The YAML files here are the robot's data; this small library reads them with errors that
# name the file and the key.
add_library(naokick_config src/yaml_reader.cpp src/yaml_checks.cpp src/number_list.cpp src/config_dir.cpp)
add_library(naokick::config ALIAS naokick_config)
target_include_directories(naokick_config PUBLIC include)
target_link_libraries(naokick_config PUBLIC naokick::lola yaml-cpp PRIVATE fmt::fmt)
