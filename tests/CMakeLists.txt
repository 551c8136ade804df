find_package(GTest REQUIRED)
include(GoogleTest)

set(NAOKICK_FIXTURES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

add_executable(naokick_unit_tests
  unit/test_decode.cpp
  unit/test_encode.cpp
)
target_link_libraries(naokick_unit_tests PRIVATE naokick::lola GTest::gtest_main nlohmann_json::nlohmann_json msgpackc-cxx)
target_compile_definitions(naokick_unit_tests PRIVATE NAOKICK_FIXTURES_DIR="${NAOKICK_FIXTURES_DIR}")
gtest_discover_tests(naokick_unit_tests)
