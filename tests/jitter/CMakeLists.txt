# The jitter suite's tests; see tests/CMakeLists.txt and docs/jitter.md.

# The jitter tool's parsing and command lines as pure functions (no process is started).
add_executable(jitter_unit_tests test_jitter_parsing.cpp)
target_link_libraries(jitter_unit_tests PRIVATE naokick::jitter GTest::gtest_main nlohmann_json::nlohmann_json fmt::fmt)
gtest_discover_tests(jitter_unit_tests)

# The short jitter run: 2500 frames (30 s) with stress-ng on the other core, beside cyclictest.
# It fails only above 0.2 % (5) missed cycles (CI machines are shared and noisy; docs/jitter.md);
# skipped (77) only when stress-ng or cyclictest is missing. Not under the robot build's
# emulator: timing under qemu says nothing about the robot or this machine.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME jitter.short
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_jitter_short.sh
      $<TARGET_FILE:naokick-tool> $<TARGET_FILE_DIR:naokick> ${CMAKE_CURRENT_BINARY_DIR}/short)
  set_tests_properties(jitter.short PROPERTIES
    RUN_SERIAL TRUE TIMEOUT 240 SKIP_RETURN_CODE 77 LABELS jitter)
endif()
