cmake_minimum_required(VERSION 3.25)
project(naokick VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(NAOKICK_BUILD_TESTS "Build the unit and integration tests" ON)
option(NAOKICK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(NAOKICK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NAOKICK_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; the fuzz preset)" OFF)

add_compile_options(-Wall -Wextra -Werror)
if(NAOKICK_FUZZ)
  # The fuzz build is clang's; where clang warns on library code that GCC passes, the warning is
  # named here (docs/fuzzing.md), narrowly, rather than changed in code fuzz/ does not own.
  add_compile_options(-Wno-unused-const-variable)
endif()
if(NAOKICK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)
# Debian 12's libmsgpack-cxx-dev installs its config as msgpackc-cxx/msgpack-config.cmake.
find_package(msgpackc-cxx REQUIRED CONFIG NAMES msgpackc-cxx msgpack)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# The programs link OpenCV's core, imgproc and calib3d only; imgcodecs is for the tests, which
# write their image files with it (docs/bundle.md: what each module would add to the bundle).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
# Debian 12's libmujoco-dev (2.2.2) ships a CMake config: mujoco::mujoco.
find_package(mujoco 2.2 REQUIRED CONFIG)

# The YAML files are data; the binaries find them at <bin>/../config, so copy them beside the build.
# configure_file re-copies a file whenever it changes (the DMS weights in config/dms/ included).
file(GLOB_RECURSE NAOKICK_CONFIG_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/config
     ${CMAKE_SOURCE_DIR}/config/*.yaml)
foreach(file ${NAOKICK_CONFIG_FILES})
  configure_file(config/${file} ${CMAKE_BINARY_DIR}/config/${file} COPYONLY)
endforeach()

add_subdirectory(lola)
add_subdirectory(config)
add_subdirectory(model)
add_subdirectory(motion)
add_subdirectory(kick)
add_subdirectory(walk)
add_subdirectory(vision)
add_subdirectory(vision/dms)
add_subdirectory(vision/offline)
add_subdirectory(fakelola)
add_subdirectory(app/naokick)
add_subdirectory(tools)
add_subdirectory(cross)

if(NAOKICK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(NAOKICK_FUZZ)
  add_subdirectory(fuzz)
endif()
