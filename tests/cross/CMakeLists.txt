# Tests of issue 6 (cross/); see tests/CMakeLists.txt.

# --- The bundle: cross/bundle, cross/launcher.cpp, config::defaultConfigDir (label bundle) ---
# The script tests bundle this build's bin/ and config/; building bundle_test_programs builds
# what they pack. Each bundle is ≈ 35 MB in a temp folder the test removes.
add_custom_target(bundle_test_programs)
add_dependencies(bundle_test_programs naokick fakelola naokick-tool naokick-launcher)
set(NAOKICK_BUNDLE_SCRIPT "${CMAKE_SOURCE_DIR}/cross/bundle")
add_test(NAME bundle.empty_root
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bundle_empty_root.sh
                 ${NAOKICK_BUNDLE_SCRIPT} ${CMAKE_BINARY_DIR} $<TARGET_FILE:fakelola>)
add_test(NAME bundle.launcher
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bundle_launcher.sh
                 ${NAOKICK_BUNDLE_SCRIPT} ${CMAKE_BINARY_DIR})
add_test(NAME bundle.deterministic
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bundle_deterministic.sh
                 ${NAOKICK_BUNDLE_SCRIPT} ${CMAKE_BINARY_DIR})
set_tests_properties(bundle.empty_root bundle.launcher bundle.deterministic PROPERTIES
                     LABELS bundle RUN_SERIAL TRUE TIMEOUT 300 SKIP_RETURN_CODE 77)
# Two bundles with tarballs: ≈ 10 s on the shared 2-core machine. `-L bundle` still matches it
# (labels are regular expressions); `-L bundle -LE bundle-slow` leaves it out.
set_tests_properties(bundle.deterministic PROPERTIES LABELS "bundle;bundle-slow")

add_executable(config_dir_tests test_config_dir.cpp)
target_link_libraries(config_dir_tests PRIVATE naokick::config GTest::gtest_main)
gtest_discover_tests(config_dir_tests PROPERTIES LABELS bundle)
# --- end of the bundle's tests ---
