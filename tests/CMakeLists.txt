find_package(GTest REQUIRED)
include(GoogleTest)

set(NAOKICK_FIXTURES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

add_executable(naokick_unit_tests
  unit/test_decode.cpp
  unit/test_encode.cpp
  unit/test_frame_reader.cpp
  unit/test_frame_log.cpp
  unit/test_client.cpp
)
target_link_libraries(naokick_unit_tests PRIVATE naokick::lola GTest::gtest_main nlohmann_json::nlohmann_json msgpackc-cxx)
target_compile_definitions(naokick_unit_tests PRIVATE NAOKICK_FIXTURES_DIR="${NAOKICK_FIXTURES_DIR}")
gtest_discover_tests(naokick_unit_tests)

add_executable(motion_unit_tests
  unit/test_safety_filter.cpp
  unit/test_motion_module.cpp
  unit/test_motion_config.cpp
  unit/test_number_list.cpp
  unit/test_stance_balance.cpp
  unit/test_centre_of_pressure.cpp
  unit/test_sag_compensation.cpp
  unit/test_sit_down.cpp
  unit/test_motion_plausibility.cpp
  unit/test_safety_config.cpp
)
target_link_libraries(motion_unit_tests PRIVATE naokick::motion GTest::gtest_main)
target_compile_definitions(motion_unit_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(motion_unit_tests)

# Its own executable: it replaces the global operator new to count allocations.
add_executable(no_allocation_tests unit/test_no_allocation.cpp unit/allocation_counter.cpp)
target_link_libraries(no_allocation_tests PRIVATE naokick::motion naokick::walk naokick::lola GTest::gtest_main)
target_compile_definitions(no_allocation_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
if(NOT NAOKICK_SANITIZE)  # ASan brings its own operator new
  gtest_discover_tests(no_allocation_tests)
endif()

# app/naokick and its config: per-robot override folders chosen by the ids LoLA reports and
# layered over the defaults, what a test robot's camera extrinsic and own DMS weights change,
# the tick's error boundary, and strict configs (duplicate, unknown keys, impossible values).
add_executable(app_unit_tests unit/test_config_layers.cpp unit/test_robot_overrides.cpp
  unit/test_tick_boundary.cpp unit/test_realtime_config.cpp unit/test_strict_config.cpp
  unit/test_command_line.cpp unit/test_approach.cpp)
target_link_libraries(app_unit_tests PRIVATE naokick::app naokick::vision_offline GTest::gtest_main)
target_compile_definitions(app_unit_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(app_unit_tests)

# naokick's real-time set-up and the tick's error boundary (app/naokick).
add_executable(realtime_setup_tests unit/test_realtime_setup.cpp)
target_link_libraries(realtime_setup_tests PRIVATE naokick::app GTest::gtest_main)
gtest_discover_tests(realtime_setup_tests)

# The real executables against each other over a real socket. Timing-sensitive: run serially.
foreach(name stand_sit reconnect kick walk auto)
  add_executable(integration_${name} integration/test_${name}.cpp)
  target_link_libraries(integration_${name} PRIVATE naokick::motion naokick::kick naokick::walk naokick::vision naokick::vision_offline opencv_imgcodecs GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(integration_${name} PRIVATE
    NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
    NAOKICK_BINARY="$<TARGET_FILE:naokick>"
    NAOKICK_FAKELOLA="$<TARGET_FILE:fakelola>")
  add_dependencies(integration_${name} naokick fakelola)
  add_test(NAME integration.${name} COMMAND integration_${name})
  set_tests_properties(integration.${name} PROPERTIES RUN_SERIAL TRUE TIMEOUT 180 LABELS integration)
  if(CMAKE_CROSSCOMPILING_EMULATOR)  # the robot build: naokick itself runs under the emulator too
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " wrapper)
    set_tests_properties(integration.${name} PROPERTIES
      ENVIRONMENT "NAOKICK_TEST_NAOKICK_WRAPPER=${wrapper}" TIMEOUT 400)
  endif()
endforeach()

# naokick against a faulty LoLA (fakelola --fault), one CTest test per fault kind
# (docs: fakelola/README.md).
add_executable(integration_faults integration/test_faults.cpp)
target_link_libraries(integration_faults PRIVATE naokick::motion GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(integration_faults PRIVATE
  NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
  NAOKICK_BINARY="$<TARGET_FILE:naokick>"
  NAOKICK_FAKELOLA="$<TARGET_FILE:fakelola>")
add_dependencies(integration_faults naokick fakelola)
foreach(case
    drop=DroppedFrames burst=ABurstOfFrames nan=ANaNPosition implausible=AnImplausiblePositionOr
    implausible_first=AnImplausiblePositionInTheFirst float64=Float64Frames
    float64_forever=Float64ForGood missing_key=FramesWithoutPosition stall=AfterAStall
    stall_forever=ASilentLoLA stop_reading=ALoLAThatStopsReading half_frame=HalfAFrame)
  string(REPLACE "=" ";" parts ${case})
  list(GET parts 0 kind)
  list(GET parts 1 test)
  add_test(NAME integration.faults.${kind} COMMAND integration_faults --gtest_filter=Faults.${test}*)
  set_tests_properties(integration.faults.${kind} PROPERTIES RUN_SERIAL TRUE TIMEOUT 60 LABELS "integration;faults")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " wrapper)
    set_tests_properties(integration.faults.${kind} PROPERTIES
      ENVIRONMENT "NAOKICK_TEST_NAOKICK_WRAPPER=${wrapper}" TIMEOUT 120)
  endif()
endforeach()
# SIGINT/SIGTERM end naokick in bounded time against a LoLA that is silent, stops reading,
# sends half a frame or floods (a misbehaving peer of the test's own, tests/unit/lola_peer.hpp).
add_executable(integration_stop_bound integration/test_stop_bound.cpp)
target_link_libraries(integration_stop_bound PRIVATE naokick::lola GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(integration_stop_bound PRIVATE
  NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
  NAOKICK_FIXTURES_DIR="${NAOKICK_FIXTURES_DIR}"
  NAOKICK_BINARY="$<TARGET_FILE:naokick>")
add_dependencies(integration_stop_bound naokick)
add_test(NAME integration.stop_bound COMMAND integration_stop_bound)
set_tests_properties(integration.stop_bound PROPERTIES RUN_SERIAL TRUE TIMEOUT 180 LABELS "integration;faults")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " wrapper)
  set_tests_properties(integration.stop_bound PROPERTIES
    ENVIRONMENT "NAOKICK_TEST_NAOKICK_WRAPPER=${wrapper}" TIMEOUT 400)
endif()

# The robot build runs on a CPU without AVX. qemu-x86_64 -cpu Nehalem traps what that CPU
# lacks: a probe built with AVX must die by SIGILL under it (so the emulator really checks),
# the same probe built for Silvermont must run, and no binary of ours contains a ymm/zmm
# register (library code such as OpenCV's picks its instructions at run time from CPUID).
if(CMAKE_CROSSCOMPILING_EMULATOR)
  add_executable(avx_probe cross/avx_probe.cpp)
  target_compile_options(avx_probe PRIVATE -mavx)
  add_executable(silvermont_probe cross/avx_probe.cpp)
  add_test(NAME cross.nehalem_traps_avx
    COMMAND bash -c "\"$@\"; rc=$?; echo \"exit $rc\"; [ $rc -eq 132 ]" _
            ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:avx_probe>)
  add_test(NAME cross.nehalem_runs_silvermont_code COMMAND silvermont_probe)
  add_test(NAME cross.no_avx_in_our_binaries
    COMMAND bash -c "for b in \"$@\"; do n=$(objdump -d \"$b\" | grep -cE '%[yz]mm'); echo \"$b: $n\"; [ $n -eq 0 ] || exit 1; done" _
            $<TARGET_FILE:naokick> $<TARGET_FILE:fakelola> $<TARGET_FILE:naokick-tool>)
  set_tests_properties(cross.nehalem_traps_avx cross.nehalem_runs_silvermont_code
    cross.no_avx_in_our_binaries PROPERTIES LABELS cross)
endif()

# fakelola's logic as pure classes (echo body, chest presses, reply accounting, replay), and
# its Server over a Unix socket in the test's own temp directory.
add_executable(fakelola_unit_tests
  unit/test_command_delay.cpp
  unit/test_fakelola_echo.cpp
  unit/test_fakelola_replies.cpp
  unit/test_fakelola_replay.cpp
  unit/test_fakelola_server.cpp
  unit/test_fakelola_lockstep.cpp
  unit/test_fakelola_faults.cpp
  unit/test_ball_track.cpp
)
target_link_libraries(fakelola_unit_tests PRIVATE naokick::fakelola GTest::gtest_main nlohmann_json::nlohmann_json msgpackc-cxx)
target_compile_definitions(fakelola_unit_tests PRIVATE
  NAOKICK_FIXTURES_DIR="${NAOKICK_FIXTURES_DIR}"
  NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(fakelola_unit_tests)

if(NAOKICK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_tick bench/bench_tick.cpp)
  target_link_libraries(bench_tick PRIVATE naokick::motion benchmark::benchmark)
  target_compile_definitions(bench_tick PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
endif()

# The robot model (model/): FK, analytic leg IK, centre of mass, stand posture.
add_executable(kinematics_unit_tests
  unit/test_kinematics_model.cpp
  unit/test_kinematics_fk.cpp
  unit/test_kinematics_ik.cpp
  unit/test_kinematics_com.cpp
  unit/test_foot_contour.cpp
  unit/test_foot_front.cpp
)
target_link_libraries(kinematics_unit_tests PRIVATE naokick::model GTest::gtest_main)
target_compile_definitions(kinematics_unit_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(kinematics_unit_tests)

if(NAOKICK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  find_package(orocos_kdl REQUIRED)  # Debian's liborocos-kdl-dev: variables only, no imported target
  add_executable(bench_leg_ik bench/bench_leg_ik.cpp)
  target_include_directories(bench_leg_ik SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_leg_ik PRIVATE naokick::model benchmark::benchmark ${orocos_kdl_LIBRARIES})
  target_compile_definitions(bench_leg_ik PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
endif()

# The walk: footsteps, the ZMP preview and the planned walk, checked by FK (walk/).
add_executable(walk_unit_tests unit/test_walk.cpp unit/test_leg_odometry.cpp
  unit/test_walk_continuation.cpp unit/test_motion_continuation.cpp)
target_link_libraries(walk_unit_tests PRIVATE naokick::walk naokick::motion GTest::gtest_main)
target_compile_definitions(walk_unit_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(walk_unit_tests)

# The KMGS planning geometry: θ, p_Bc, foot contour fit and contact, the cubic segments, kick.yaml.
add_executable(kick_unit_tests
  unit/test_kick_geometry.cpp
  unit/test_servo_lead.cpp
  unit/test_kick_contact.cpp
  unit/test_kick_segments.cpp
  unit/test_kick_config.cpp
  unit/test_kick_plan.cpp
  unit/test_kick_whole_body_clearance.cpp
  unit/test_kick_ball_clearance.cpp
  unit/test_kick_zmp.cpp
)
target_link_libraries(kick_unit_tests PRIVATE naokick::kick naokick::motion GTest::gtest_main)
target_compile_definitions(kick_unit_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(kick_unit_tests)

# The whole-body kick planned (each plan ~0.5 s): Table II, refusals, the paper's experiments.
add_executable(kick_plan_tests
  unit/test_kick_whole_body.cpp
  unit/test_kick_pass.cpp
  unit/test_swing_torque.cpp
  unit/test_kick_experiments.cpp
  unit/test_kick_search_stability.cpp
  unit/test_kick_golden.cpp
  unit/test_kick_warm_starts.cpp
)
target_link_libraries(kick_plan_tests PRIVATE naokick::kick naokick::motion fmt::fmt GTest::gtest_main)
target_compile_definitions(kick_plan_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
  NAOKICK_FIXTURES_DIR="${NAOKICK_FIXTURES_DIR}" NAOKICK_KICK_SOURCE_DIR="${CMAKE_SOURCE_DIR}/kick")
gtest_discover_tests(kick_plan_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300 LABELS kick-plan)

if(NAOKICK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_kick bench/bench_kick.cpp)
  target_link_libraries(bench_kick PRIVATE naokick::kick naokick::motion benchmark::benchmark fmt::fmt)
  target_compile_definitions(bench_kick PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
  add_executable(bench_dms bench/bench_dms.cpp)
  target_link_libraries(bench_dms PRIVATE naokick::vision naokick::vision_offline benchmark::benchmark fmt::fmt)
  target_compile_definitions(bench_dms PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
endif()

# The DMS network (paper §II-B): MLP forward pass and gradient check, training, weight files.
add_executable(dms_unit_tests
  unit/test_dms_mlp.cpp
  unit/test_dms_training.cpp
  unit/test_dms_io.cpp
)
target_link_libraries(dms_unit_tests PRIVATE naokick::dms GTest::gtest_main fmt::fmt)
gtest_discover_tests(dms_unit_tests)

# Its own executable: it replaces the global operator new to count allocations in Mlp::infer.
add_executable(dms_no_allocation_tests unit/test_dms_no_allocation.cpp unit/allocation_counter.cpp)
target_link_libraries(dms_no_allocation_tests PRIVATE naokick::dms naokick::vision naokick::vision_offline GTest::gtest_main)
target_compile_definitions(dms_no_allocation_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
if(NOT NAOKICK_SANITIZE)  # ASan brings its own operator new
  gtest_discover_tests(dms_no_allocation_tests)
endif()

# Camera model, projection, synthetic renderer, red-ball and goal-post detectors, the DMS placer.
add_executable(vision_unit_tests
  unit/test_vision_camera.cpp
  unit/test_vision_projection.cpp
  unit/test_vision_ball.cpp
  unit/test_vision_goal_posts.cpp
  unit/test_vision_dms.cpp
)
target_link_libraries(vision_unit_tests PRIVATE naokick::vision naokick::vision_offline GTest::gtest_main)
target_compile_definitions(vision_unit_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(vision_unit_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)

# The calibrated-pinhole baseline: rendered checkerboards, their corners, cv::calibrateCamera.
add_executable(vision_calibration_tests unit/test_vision_calibration.cpp)
target_link_libraries(vision_calibration_tests PRIVATE naokick::vision_offline GTest::gtest_main)
target_compile_definitions(vision_calibration_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(vision_calibration_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)

# Camera sources: V4L2 device checks, image files read and written (against imgcodecs), image folders, frame health, the supervisor's reopen
# back-off, capture settings, and the lock-free latest-value mailbox.
add_executable(vision_sources_tests
  unit/test_vision_sources.cpp
  unit/test_vision_mailbox.cpp
  unit/test_image_io.cpp
)
target_link_libraries(vision_sources_tests PRIVATE naokick::vision naokick::vision_offline opencv_imgcodecs GTest::gtest_main Threads::Threads)
target_compile_definitions(vision_sources_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(vision_sources_tests DISCOVERY_TIMEOUT 30)

# Onto the robot: the bundle in an empty root and the robot build under qemu
# (cross/), cross/deploy against sshd on loopback (deploy/), the short jitter run (jitter/).
add_subdirectory(cross)
add_subdirectory(deploy)
add_subdirectory(jitter)

# fakelola's physics body: the generated MJCF against the kinematic model, the servos, the
# sensors, and the body standing (physics/).
add_executable(physics_tests
  physics/test_physics_ball.cpp
  physics/test_physics_config.cpp
  physics/test_physics_foot_front.cpp
  physics/test_physics_model.cpp
  physics/test_physics_servo.cpp
  physics/test_physics_stand.cpp
  physics/test_physics_torso_track.cpp
)
target_link_libraries(physics_tests PRIVATE naokick::physics naokick::motion GTest::gtest_main)
target_compile_definitions(physics_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(physics_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim)

# Drivers of lockstep runs against the physics body (fakelola --sim against naokick). Not in
# the robot build's emulated run: the physics is the laptop's, not the robot's.
function(naokick_sim_driver name)
  add_executable(integration_sim_${name} integration/test_sim_${name}.cpp)
  target_link_libraries(integration_sim_${name} PRIVATE naokick::lola GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(integration_sim_${name} PRIVATE
    NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
    NAOKICK_BINARY="$<TARGET_FILE:naokick>"
    NAOKICK_FAKELOLA="$<TARGET_FILE:fakelola>")
  add_dependencies(integration_sim_${name} naokick fakelola)
endfunction()

# Kicks in the physics body.
naokick_sim_driver(kick)
add_test(NAME sim.table2_kick COMMAND integration_sim_kick --gtest_filter=SimKick.TableTwo*)
add_test(NAME sim.straight_kick COMMAND integration_sim_kick --gtest_filter=SimKick.Straight*)
add_test(NAME sim.left_kick COMMAND integration_sim_kick --gtest_filter=SimKick.ToTheLeft*)
add_test(NAME sim.stand_sit COMMAND integration_sim_kick --gtest_filter=SimSitDown.Stand*)
add_test(NAME sim.kicks COMMAND integration_sim_kick --gtest_filter=SimKick.ThreeKicks*)
add_test(NAME sim.after_client_option COMMAND integration_sim_kick
         --gtest_filter=SimSitDown.AfterTheClient*)
set_tests_properties(sim.table2_kick sim.straight_kick sim.left_kick sim.stand_sit sim.kicks
                     sim.after_client_option PROPERTIES RUN_SERIAL TRUE TIMEOUT 120 LABELS sim)

# A short walk in the physics body, lockstep (docs/walk.md).
naokick_sim_driver(walk)
add_test(NAME sim.walk_forward COMMAND integration_sim_walk --gtest_filter=SimWalk.Forward*)
add_test(NAME sim.walk_turn COMMAND integration_sim_walk --gtest_filter=SimWalk.Turning*)
add_test(NAME sim.walk_changes COMMAND integration_sim_walk --gtest_filter=SimWalk.AVelocity*)
add_test(NAME sim.walk_turn_mean_gyro COMMAND integration_sim_walk
         --gtest_filter=SimWalk.WithTheFrameMeanGyro*)
set_tests_properties(sim.walk_forward sim.walk_turn sim.walk_changes sim.walk_turn_mean_gyro PROPERTIES RUN_SERIAL TRUE TIMEOUT 120 LABELS sim)

# The approach (naokick --approach): a far ball walked to by the odometry, then kicked.
naokick_sim_driver(approach)
add_test(NAME sim.approach COMMAND integration_sim_approach)
set_tests_properties(sim.approach PROPERTIES RUN_SERIAL TRUE TIMEOUT 180 LABELS sim)

# A push topples the physics body: naokick falls safe and finishes (docs/safety.md).
naokick_sim_driver(fall)
add_test(NAME sim.fall COMMAND integration_sim_fall)
set_tests_properties(sim.fall PROPERTIES RUN_SERIAL TRUE TIMEOUT 120 LABELS sim)

# naokick-tool experiment (docs/experiments.md): its pure parts (placement draws, the floor
# through the foot's curvature, judging a trial, aggregating trials), the --dms estimate of a
# rendered frame, and one kick end to end.
add_executable(experiment_unit_tests unit/test_experiment_stats.cpp unit/test_experiment_dms.cpp)
target_link_libraries(experiment_unit_tests PRIVATE naokick::experiment GTest::gtest_main nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(experiment_unit_tests PRIVATE NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
gtest_discover_tests(experiment_unit_tests)

# One kick of Table II through the whole harness. Asserts the records, not the physics.
if(NOT CMAKE_CROSSCOMPILING)
  add_executable(experiment_one_kick_test experiment/test_experiment_one_kick.cpp)
  target_link_libraries(experiment_one_kick_test PRIVATE naokick::tool_common GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(experiment_one_kick_test PRIVATE
    NAOKICK_TOOL="$<TARGET_FILE:naokick-tool>"
    NAOKICK_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
    NAOKICK_EXPERIMENT_OUT="${CMAKE_CURRENT_BINARY_DIR}/experiment/one_kick")
  add_dependencies(experiment_one_kick_test naokick-tool naokick fakelola)
  add_test(NAME experiment.one_kick COMMAND experiment_one_kick_test)
  set_tests_properties(experiment.one_kick PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 LABELS experiment)
endif()

# naokick-tool's command-line checks: bad pixels, head poses, seeds, angles refused, exit ≠ 0.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME tool.input_checks
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tool/check_tool_input.py
                 $<TARGET_FILE:naokick-tool> ${CMAKE_SOURCE_DIR}/config)
set_tests_properties(tool.input_checks PROPERTIES TIMEOUT 60)

# The tree's own rules: the folders' include arrows run one way (scripts/check-layers); README
# fits a screen, every doc link resolves, no table is split (scripts/check-docs); no function
# outside tests/ over 80 lines (scripts/check-function-length).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME tree.layers COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/scripts/check-layers)
add_test(NAME tree.docs COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/scripts/check-docs)
add_test(NAME tree.function_length
         COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/scripts/check-function-length)
set_tests_properties(tree.layers tree.docs tree.function_length PROPERTIES LABELS tree)
