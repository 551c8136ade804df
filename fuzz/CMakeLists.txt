# libFuzzer targets (docs/fuzzing.md): fuzz_<name> from <name>.cpp, seeded from corpus/<name>/;
# `fuzz` builds them all. The fuzz preset compiles every library with -fsanitize=fuzzer-no-link
# (coverage for libFuzzer) and ASan + UBSan; only these executables link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "NAOKICK_FUZZ needs clang's libFuzzer: configure with the fuzz preset")
endif()

add_custom_target(fuzz)

# The independent msgpack object-API decoder the decoder and reader targets compare against.
add_library(naokick_fuzz_oracle STATIC msgpack_oracle.cpp)
target_link_libraries(naokick_fuzz_oracle PUBLIC naokick::lola PRIVATE msgpackc-cxx)
add_library(naokick_fuzz_config STATIC config_fuzz.cpp)
target_link_libraries(naokick_fuzz_config PUBLIC naokick::config)

function(naokick_fuzz_target name)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  add_dependencies(fuzz fuzz_${name})
endfunction()

naokick_fuzz_target(sensor_decoder naokick_fuzz_oracle)
naokick_fuzz_target(actuator_decoder naokick_fuzz_oracle)
naokick_fuzz_target(frame_reader naokick_fuzz_oracle)
naokick_fuzz_target(frame_log naokick::lola)
naokick_fuzz_target(config_motion naokick_fuzz_config naokick::motion)
naokick_fuzz_target(config_joints naokick_fuzz_config naokick::model)
naokick_fuzz_target(config_kick naokick_fuzz_config naokick::kick)
naokick_fuzz_target(config_walk naokick_fuzz_config naokick::walk)
naokick_fuzz_target(config_robot naokick_fuzz_config naokick::model)
