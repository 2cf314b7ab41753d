# Tests, labelled by kind: unit (no DDS), statistical (the paper's findings over many
# seeds), dds (talks through the configured vendor), cross_vendor (this build with the
# other vendor's, VIEWPLAN_PEER_BUILD), lint.
# Every test that touches DDS gets its own domain id, from VIEWPLAN_TEST_DOMAIN_BASE up,
# so that tests and build trees run in parallel never cross-talk. Keep ids below
# VIEWPLAN_FIRST_LEASED_DOMAIN (70): from there to 101 are the ids that `viewplan run`
# leases when no --domain is given (a sweep's or compare's runs inside a test), and a
# fixed id among them is shared, now and then, with a run that another test started (the
# ASan tree's ids 70-85 once did: two tests failed together, 1 CI step in 5). Above 101
# RTPS ports (7400 + 250 * id + small offsets) fall inside Linux's ephemeral range.
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)  # test programs with options

set_property(GLOBAL PROPERTY VIEWPLAN_NEXT_TEST_DOMAIN ${VIEWPLAN_TEST_DOMAIN_BASE})
# viewplan_test_domain(<var>): the next free test domain id.
function(viewplan_test_domain out)
  get_property(domain GLOBAL PROPERTY VIEWPLAN_NEXT_TEST_DOMAIN)
  if(NOT domain LESS VIEWPLAN_FIRST_LEASED_DOMAIN)
    message(FATAL_ERROR "test domain id ${domain} is not below ${VIEWPLAN_FIRST_LEASED_DOMAIN}, "
                        "where the ids that `viewplan run` leases begin: lower "
                        "VIEWPLAN_TEST_DOMAIN_BASE (${VIEWPLAN_TEST_DOMAIN_BASE})")
  endif()
  math(EXPR next "${domain} + 1")
  set_property(GLOBAL PROPERTY VIEWPLAN_NEXT_TEST_DOMAIN ${next})
  set(${out} ${domain} PARENT_SCOPE)
endfunction()

# viewplan_add_dds_test(NAME <n> COMMAND <cmd...> LABELS <l...> [ENVIRONMENT <k=v...>] [TIMEOUT s])
function(viewplan_add_dds_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "COMMAND;LABELS;ENVIRONMENT" ${ARGN})
  viewplan_test_domain(domain)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_COMMAND})
  set_tests_properties(${ARG_NAME} PROPERTIES
    LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "VIEWPLAN_TEST_DOMAIN=${domain};${ARG_ENVIRONMENT}")
endfunction()

add_library(viewplan_test_support INTERFACE)
target_include_directories(viewplan_test_support INTERFACE support)
target_link_libraries(viewplan_test_support INTERFACE viewplan::transport)

# ---------------------------------------------------------------- science core
foreach(name geometry_walking stereo_camera ekf block_posterior planner planner_exactness
    world estimator run_record evaluation simulation scenario_yaml camera_calibration
    camera_assignment task_bids active_set deferred_landmarks passive_landmarks strategy prior_means)
  add_executable(${name}_test core/${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE viewplan::core GTest::gtest_main)
  viewplan_set_warnings(${name}_test)
  add_test(NAME core_${name} COMMAND ${name}_test)
  set_tests_properties(core_${name} PROPERTIES LABELS unit TIMEOUT 120)
endforeach()
# The exact planner against the per-direction references on 200 random scenes: 30 s in a
# normal build, many minutes under ASan, so labelled exactness (not unit) and left out of
# the sanitizer tree, which runs -L unit.
set_tests_properties(core_planner_exactness PROPERTIES LABELS exactness TIMEOUT 300)
# Landmarks held out of the filter against the dense filter: 12 short walks in the unit
# test, issue 38's 200 walks of 2 000 instants each labelled statistical (one CI tree).
set_tests_properties(core_deferred_landmarks PROPERTIES
                     ENVIRONMENT "GTEST_FILTER=-*Statistical*")
add_test(NAME core_deferred_landmarks_long COMMAND deferred_landmarks_test
                                            --gtest_filter=*Statistical*)
set_tests_properties(core_deferred_landmarks_long PROPERTIES LABELS statistical TIMEOUT 600)
# Landmarks parked with a ghost block against the dense filter: likewise.
set_tests_properties(core_passive_landmarks PROPERTIES ENVIRONMENT "GTEST_FILTER=-*Statistical*")
add_test(NAME core_passive_landmarks_long COMMAND passive_landmarks_test
                                           --gtest_filter=*Statistical*)
set_tests_properties(core_passive_landmarks_long PROPERTIES LABELS statistical TIMEOUT 600)
# The estimator at 1 000 landmarks over 10 000 instants: minutes, so not in the sanitizer
# tree either.
add_executable(ekf_large_test core/ekf_large_test.cpp)
target_link_libraries(ekf_large_test PRIVATE viewplan::core GTest::gtest_main)
viewplan_set_warnings(ekf_large_test)
add_test(NAME core_ekf_large COMMAND ekf_large_test)
set_tests_properties(core_ekf_large PROPERTIES LABELS statistical TIMEOUT 900)
target_compile_definitions(ekf_large_test PRIVATE
  VIEWPLAN_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
# The paper's findings over 50 seeds: seconds in a normal build, so not in the sanitizer tree.
add_executable(reproduction_test core/reproduction_test.cpp)
target_link_libraries(reproduction_test PRIVATE viewplan::core GTest::gtest_main)
viewplan_set_warnings(reproduction_test)
add_test(NAME core_reproduction COMMAND reproduction_test)
set_tests_properties(core_reproduction PROPERTIES LABELS statistical TIMEOUT 600)
# The robot filter's consistency over 50 seeds, with sampled and with zero initial errors.
add_executable(consistency_test core/consistency_test.cpp)
target_link_libraries(consistency_test PRIVATE viewplan::core GTest::gtest_main)
viewplan_set_warnings(consistency_test)
add_test(NAME core_consistency COMMAND consistency_test)
set_tests_properties(core_consistency PROPERTIES LABELS statistical TIMEOUT 600)

target_compile_definitions(scenario_yaml_test PRIVATE
  VIEWPLAN_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# ---------------------------------------------------------------- images (issue 17)
add_executable(imaging_test imaging/imaging_test.cpp imaging/calibration_test.cpp
  imaging/rectification_test.cpp)
target_link_libraries(imaging_test PRIVATE viewplan::imaging GTest::gtest_main)
viewplan_set_warnings(imaging_test)
add_test(NAME imaging_pipeline COMMAND imaging_test)
set_tests_properties(imaging_pipeline PROPERTIES LABELS unit TIMEOUT 120)
# The calibration check tool (issue 17): estimates the lens back from rendered checkerboards.
add_test(NAME imaging_calibration_check
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/imaging/calibration_check_test.sh"
          "$<TARGET_FILE:viewplan_calibration_check>"
          "${CMAKE_CURRENT_SOURCE_DIR}/integration/image_model_short.yaml" "${PROJECT_SOURCE_DIR}/scenarios/paper_dynamic.yaml")
set_tests_properties(imaging_calibration_check PROPERTIES LABELS unit TIMEOUT 120)

# ---------------------------------------------------------------- transport
# The tests above are the science's, whose time is their own computing; those below test
# programs and transports (cmake/ViewplanGlueOptimization.cmake).
viewplan_glue_optimization()
add_executable(mcap_writer_test mcap/mcap_writer_test.cpp)
target_link_libraries(mcap_writer_test PRIVATE viewplan::mcap viewplan::transport GTest::gtest_main)
viewplan_set_warnings(mcap_writer_test)
add_test(NAME mcap_writer COMMAND mcap_writer_test)
set_tests_properties(mcap_writer PROPERTIES LABELS unit TIMEOUT 30)
add_executable(mcap_reader_mutations_test mcap/mcap_reader_mutations_test.cpp)
target_link_libraries(mcap_reader_mutations_test PRIVATE viewplan::mcap GTest::gtest_main)
viewplan_set_warnings(mcap_reader_mutations_test)
add_test(NAME mcap_reader_mutations COMMAND mcap_reader_mutations_test)
set_tests_properties(mcap_reader_mutations PROPERTIES LABELS "unit;robustness" TIMEOUT 60)

add_executable(ros_discovery_test transport/ros_discovery_test.cpp)
target_link_libraries(ros_discovery_test PRIVATE viewplan::transport GTest::gtest_main)
viewplan_set_warnings(ros_discovery_test)
add_test(NAME transport_ros_discovery COMMAND ros_discovery_test)
set_tests_properties(transport_ros_discovery PROPERTIES LABELS unit TIMEOUT 30)

add_executable(transport_contract_test transport/transport_contract_test.cpp)
target_link_libraries(transport_contract_test
  PRIVATE viewplan_test_support viewplan::ros_graph GTest::gtest_main)
viewplan_set_warnings(transport_contract_test)
viewplan_add_dds_test(NAME transport_contract_inproc LABELS unit TIMEOUT 60
  COMMAND transport_contract_test --gtest_filter=*inproc*:RosGraph.*)
viewplan_add_dds_test(NAME transport_contract_dds LABELS dds TIMEOUT 180
  COMMAND transport_contract_test --gtest_filter=*dds*:DdsParticipant.*)

# The fault decorator (transport/faults.hpp) on the in-memory network.
add_executable(faults_test transport/faults_test.cpp)
target_link_libraries(faults_test PRIVATE viewplan_test_support GTest::gtest_main)
viewplan_set_warnings(faults_test)
add_test(NAME transport_faults COMMAND faults_test)
set_tests_properties(transport_faults PROPERTIES LABELS unit TIMEOUT 60)

add_executable(viewplan_echo_peer transport/echo_peer.cpp)
target_link_libraries(viewplan_echo_peer PRIVATE viewplan_test_support)
viewplan_set_warnings(viewplan_echo_peer)

add_executable(transport_process_test transport/transport_process_test.cpp)
target_link_libraries(transport_process_test PRIVATE viewplan_test_support GTest::gtest_main)
target_compile_definitions(transport_process_test PRIVATE
  VIEWPLAN_DEFAULT_ECHO_PEER="$<TARGET_FILE:viewplan_echo_peer>")
add_dependencies(transport_process_test viewplan_echo_peer)
viewplan_set_warnings(transport_process_test)
viewplan_add_dds_test(NAME transport_two_processes LABELS dds TIMEOUT 180
  COMMAND transport_process_test)

# The interim main job: two child processes exchange ticks on the domain given.
viewplan_test_domain(demo_domain)
add_test(NAME transport_demo
  COMMAND viewplan_transport_demo --count 20 --rate 200 --domain ${demo_domain})
set_tests_properties(transport_demo PROPERTIES LABELS dds TIMEOUT 60)

# ---------------------------------------------------------------- cross-vendor
if(VIEWPLAN_PEER_BUILD)
  load_cache("${VIEWPLAN_PEER_BUILD}" READ_WITH_PREFIX PEER_ VIEWPLAN_DDS)
  if(NOT PEER_VIEWPLAN_DDS OR PEER_VIEWPLAN_DDS STREQUAL VIEWPLAN_DDS)
    message(FATAL_ERROR "VIEWPLAN_PEER_BUILD='${VIEWPLAN_PEER_BUILD}' must be a configured build "
                        "tree of the other DDS vendor (it has '${PEER_VIEWPLAN_DDS}', this is '${VIEWPLAN_DDS}')")
  endif()
  set(peer_tests "${VIEWPLAN_PEER_BUILD}/tests")
  # This vendor writes first and reads the echo; the peer vendor echoes.
  viewplan_add_dds_test(NAME transport_cross_vendor_${VIEWPLAN_DDS}_to_${PEER_VIEWPLAN_DDS}
    LABELS cross_vendor TIMEOUT 180
    COMMAND transport_process_test
    ENVIRONMENT "VIEWPLAN_ECHO_PEER=${peer_tests}/viewplan_echo_peer")
  # And the other way round.
  viewplan_add_dds_test(NAME transport_cross_vendor_${PEER_VIEWPLAN_DDS}_to_${VIEWPLAN_DDS}
    LABELS cross_vendor TIMEOUT 180
    COMMAND "${peer_tests}/transport_process_test"
    ENVIRONMENT "VIEWPLAN_ECHO_PEER=$<TARGET_FILE:viewplan_echo_peer>")
endif()

# ---------------------------------------------------------------- lint
add_test(NAME lint_layers COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/check-layers.sh")
add_test(NAME lint_format COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/check-format.sh")
add_test(NAME lint_function_length
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/check-function-length.py" 80)
add_test(NAME lint_unknown_vendor_fails_configure
  COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/check-unknown-vendor.sh" "${CMAKE_COMMAND}")
add_test(NAME lint_test_names
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/check-test-names.py"
          "${CMAKE_CTEST_COMMAND}" "${CMAKE_BINARY_DIR}")
add_test(NAME lint_idlgen_rejects_unsupported_idl
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tests/idl/idlgen_test.py"
          "${VIEWPLAN_IDLGEN}")
# docker/Dockerfile's self-contained build (users' default) would build: the compose test
# builds its "prebuilt" target from CI's executables instead (tests/compose/).
add_test(NAME lint_dockerfile
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/compose/dockerfile_check.py"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(lint_layers lint_format lint_function_length lint_unknown_vendor_fails_configure
  lint_test_names lint_idlgen_rejects_unsupported_idl lint_dockerfile PROPERTIES LABELS lint TIMEOUT 120
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")

# ---------------------------------------------------------------- services
# The services' unit tests, by the part they test; each runs services as threads over the
# in-memory transport, so each links every service.
foreach(unit runtime/runtime_test planner/planner_service_test world/world_service_test
    estimator/estimator_service_test recorder/recorder_service_test
    assigner/assigner_service_test cli/supervisor_test)
  get_filename_component(name ${unit} NAME)
  add_executable(${name} ${unit}.cpp)
  target_link_libraries(${name} PRIVATE viewplan_test_support viewplan::supervisor
                                         ${VIEWPLAN_SERVICE_LIBRARIES}
                                         nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main)
  viewplan_set_warnings(${name})
  # The test is named <room>_<what> (tests/README.md): runtime_library, planner_service, ...
  get_filename_component(room ${unit} DIRECTORY)
  string(REGEX REPLACE "_test$" "" what ${name})
  if(what STREQUAL room)
    set(what ${room}_library)
  elseif(NOT what MATCHES "^${room}_")
    set(what ${room}_${what})
  endif()
  add_test(NAME ${what} COMMAND ${name})
  set_tests_properties(${what} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

# The run settings' one field list (services/runtime/include/viewplan/services/setting_options.hpp).
add_executable(setting_options_test runtime/setting_options_test.cpp)
target_link_libraries(setting_options_test PRIVATE viewplan::runtime GTest::gmock GTest::gtest_main)
viewplan_set_warnings(setting_options_test)
add_test(NAME runtime_setting_options COMMAND setting_options_test)
set_tests_properties(runtime_setting_options PROPERTIES LABELS unit TIMEOUT 60)

# The camera's images as ROS 2 messages (services/camera/camera_images.hpp), decoded by
# OpenCV's imgcodecs, not by the libpng that encoded them.
include(ViewplanOpenCV)
viewplan_find_opencv(imgcodecs)
add_executable(camera_images_test camera/camera_images_test.cpp)
target_link_libraries(camera_images_test PRIVATE viewplan_camera_service viewplan::opencv_imgcodecs
                                                 GTest::gtest_main)
viewplan_set_warnings(camera_images_test)
add_test(NAME camera_images COMMAND camera_images_test)
set_tests_properties(camera_images PROPERTIES LABELS unit TIMEOUT 60)

add_executable(sweep_test cli/sweep_plan_test.cpp)
target_link_libraries(sweep_test PRIVATE viewplan::sweep_plan GTest::gmock GTest::gtest_main)
viewplan_set_warnings(sweep_test)
add_test(NAME cli_sweep_plan COMMAND sweep_test)
set_tests_properties(cli_sweep_plan PROPERTIES LABELS unit TIMEOUT 60)

add_test(NAME cli_scenario_command
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/scenario_command.sh" "${VIEWPLAN_BIN_DIR}/viewplan"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli_scenario_command PROPERTIES LABELS unit TIMEOUT 60)

# Integration: CTest starts the real executables. Every strategy, lockstep over DDS, as
# separate processes, against the in-process run of the same seed.
set(viewplan_exe "${VIEWPLAN_BIN_DIR}/viewplan")
# The compose files (`viewplan compose`'s output, checked in for the paper's S3) and the
# image's executables against what the services' registrations say a run has (`viewplan
# services`): no hand-written list drifts.
add_test(NAME lint_compose_services
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/compose/compose_services_check.py"
          "${viewplan_exe}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(lint_compose_services PROPERTIES LABELS lint TIMEOUT 60)
set(paper_dynamic "${PROJECT_SOURCE_DIR}/scenarios/paper_dynamic.yaml")
# S4 (issue 20) on the two-object scene: three task planners and the assignment process.
viewplan_test_domain(domain)
add_test(NAME integration_S4_dds_matches_inproc
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/run_dds_matches_inproc.sh"
          "${viewplan_exe}" "${PROJECT_SOURCE_DIR}/scenarios/paper_multi_object.yaml" S4 2 ${domain})
set_tests_properties(integration_S4_dds_matches_inproc PROPERTIES LABELS dds TIMEOUT 180)
# ... and with three cameras, one mounted off the head with its own limits, and four
# people: twelve processes.
viewplan_test_domain(domain)
add_test(NAME integration_S4_three_cameras_dds_matches_inproc
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/run_dds_matches_inproc.sh"
          "${viewplan_exe}" "${PROJECT_SOURCE_DIR}/scenarios/plaza_3_cameras.yaml" S4 2 ${domain})
set_tests_properties(integration_S4_three_cameras_dds_matches_inproc PROPERTIES LABELS dds TIMEOUT 180)
# S4 in real time at 100 Hz on the three-camera plaza (all four people move), then with its
# bids held up past the assigner's deadline: late bids counted per task (issue 40).
viewplan_test_domain(domain)
add_test(NAME integration_S4_realtime_late_bids
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/s4_realtime.sh"
          "${viewplan_exe}" "${PROJECT_SOURCE_DIR}/scenarios/plaza_3_cameras.yaml" ${domain})
set_tests_properties(integration_S4_realtime_late_bids PROPERTIES LABELS dds TIMEOUT 120)
foreach(strategy S1 S2 S3)
  viewplan_test_domain(domain)
  add_test(NAME integration_${strategy}_dds_matches_inproc
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/run_dds_matches_inproc.sh"
            "${viewplan_exe}" "${paper_dynamic}" ${strategy} 2 ${domain})
  set_tests_properties(integration_${strategy}_dds_matches_inproc PROPERTIES LABELS dds TIMEOUT 180)
endforeach()
# Issue 39: the filters started at a draw of their priors, with landmarks held out at them:
# the estimator and the recorder draw them from the run's seed in their own processes.
viewplan_test_domain(domain)
add_test(NAME integration_sampled_initial_error_dds_matches_inproc
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/run_dds_matches_inproc.sh"
          "${viewplan_exe}" "${CMAKE_CURRENT_SOURCE_DIR}/integration/sampled_initial_error.yaml"
          S3 2 ${domain})
set_tests_properties(integration_sampled_initial_error_dds_matches_inproc PROPERTIES LABELS dds
                     TIMEOUT 180)
# The image model (issue 17): rendering and detection are deterministic, so its DDS run
# too equals the in-process one byte for byte.
viewplan_test_domain(domain)
add_test(NAME integration_image_model_dds_matches_inproc
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/run_dds_matches_inproc.sh"
          "${viewplan_exe}" "${CMAKE_CURRENT_SOURCE_DIR}/integration/image_model_short.yaml" S3 1
          ${domain})
set_tests_properties(integration_image_model_dds_matches_inproc PROPERTIES LABELS dds TIMEOUT 240)
# Issue 38: a map of 1 000 landmarks with ranged cameras, whose estimates carry the active
# block's covariance only: the coupled filter's (S1) and the localization filter's (S3) DDS
# runs equal their in-process ones (tests/integration/floor_1000_short.yaml: 12 steps).
# Label scale too: the ASan tree leaves them out (its dense 3 000-dimensional filter takes
# longer than lockstep's 10 s a hop there).
foreach(strategy S1 S3)
  viewplan_test_domain(domain)
  add_test(NAME integration_${strategy}_large_map_dds_matches_inproc
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/run_dds_matches_inproc.sh"
            "${viewplan_exe}" "${CMAKE_CURRENT_SOURCE_DIR}/integration/floor_1000_short.yaml"
            ${strategy} 1 ${domain})
  set_tests_properties(integration_${strategy}_large_map_dds_matches_inproc PROPERTIES
                       LABELS "dds;scale" TIMEOUT 300)
endforeach()
# --source video:DIR and video:FILE: a run that measures the images another run dumped, or
# a lossless video made of them, gives its results.
if(VIEWPLAN_VIDEOIO)
  viewplan_find_opencv(videoio)
  add_executable(pack_stereo_video camera/pack_stereo_video.cpp)
  target_link_libraries(pack_stereo_video PRIVATE viewplan::opencv_videoio
                                                  viewplan::opencv_imgcodecs viewplan::opencv_core)
  viewplan_set_warnings(pack_stereo_video)
  set(video_packer "$<TARGET_FILE:pack_stereo_video>")
else()
  set(video_packer "none")
endif()
viewplan_test_domain(domain)
add_test(NAME integration_video_source_replays_dumped_images
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/video_source_test.sh"
          "${viewplan_exe}" "${CMAKE_CURRENT_SOURCE_DIR}/integration/image_model_short.yaml"
          ${domain} "${video_packer}")
set_tests_properties(integration_video_source_replays_dumped_images PROPERTIES LABELS dds TIMEOUT 240)
# --calibration DIR: the cameras measure with ROS camera_info files; bad ones exit 2.
viewplan_test_domain(domain)
add_test(NAME integration_calibration_file
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/calibration_file_test.sh"
          "${viewplan_exe}" "$<TARGET_FILE:viewplan_calibration_check>"
          "${VIEWPLAN_BIN_DIR}/viewplan_camera"
          "${CMAKE_CURRENT_SOURCE_DIR}/integration/image_model_short.yaml" ${domain})
set_tests_properties(integration_calibration_file PROPERTIES LABELS dds TIMEOUT 240)
viewplan_test_domain(domain)
add_test(NAME integration_kill_one_service
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/robustness/kill_one_service.sh"
          "${viewplan_exe}" "${paper_dynamic}" ${domain})
set_tests_properties(integration_kill_one_service PROPERTIES LABELS "dds;robustness" TIMEOUT 120)

if(VIEWPLAN_PEER_BUILD)
  # Mixed vendors: the cameras, the estimator and one planner (S3's ot planner, S1's
  # coordinator) from the other vendor's tree. --bin-dir-for takes only services of the
  # run (or a kind: "camera" is both cameras).
  set(peer_bin "${VIEWPLAN_PEER_BUILD}/bin")
  foreach(strategy S1 S3)
    if(strategy STREQUAL "S3")
      set(peer_planner "planner/ot")
    else()
      set(peer_planner "planner/decide")
    endif()
    viewplan_test_domain(domain)
    add_test(NAME integration_${strategy}_mixed_vendors_matches_inproc
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/run_dds_matches_inproc.sh"
              "${viewplan_exe}" "${paper_dynamic}" ${strategy} 3 ${domain}
              --bin-dir-for "camera=${peer_bin}" --bin-dir-for "estimator=${peer_bin}"
              --bin-dir-for "${peer_planner}=${peer_bin}")
    set_tests_properties(integration_${strategy}_mixed_vendors_matches_inproc PROPERTIES
      LABELS cross_vendor TIMEOUT 240)
  endforeach()
  # S4 with three cameras: the shoulder camera, one object's planner and the assignment
  # from the other vendor's tree.
  viewplan_test_domain(domain)
  add_test(NAME integration_S4_three_cameras_mixed_vendors_matches_inproc
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/run_dds_matches_inproc.sh"
            "${viewplan_exe}" "${PROJECT_SOURCE_DIR}/scenarios/plaza_3_cameras.yaml" S4 3 ${domain}
            --bin-dir-for "camera/shoulder=${peer_bin}" --bin-dir-for "assigner=${peer_bin}"
            --bin-dir-for "planner/object_101=${peer_bin}")
  set_tests_properties(integration_S4_three_cameras_mixed_vendors_matches_inproc PROPERTIES
    LABELS cross_vendor TIMEOUT 240)
endif()
viewplan_test_domain(domain)
add_test(NAME integration_realtime_counts_deadline_misses
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/realtime_counts_misses.sh"
          "${viewplan_exe}" "${paper_dynamic}" ${domain})
set_tests_properties(integration_realtime_counts_deadline_misses PROPERTIES LABELS dds TIMEOUT 120)

# Services started elsewhere (one container each in deploy/docker-compose.yml), supervised
# by `viewplan run --external-services`.
viewplan_test_domain(domain)
add_test(NAME integration_external_services
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/integration/external_services.sh"
          "${viewplan_exe}" "${paper_dynamic}" ${domain})
set_tests_properties(integration_external_services PROPERTIES LABELS dds TIMEOUT 120)

# ---------------------------------------------------------------- robustness (docs/reliability.md)
# Bad scenario files: exit code 2, one error naming file, key and value, no results folder.
add_test(NAME robustness_bad_scenarios
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/robustness/bad_scenarios.py"
          "${VIEWPLAN_BIN_DIR}" "${PROJECT_SOURCE_DIR}/scenarios/paper_static.yaml")
set_tests_properties(robustness_bad_scenarios PROPERTIES LABELS robustness TIMEOUT 300)

# A restarted estimator's predicted-through instants, listed in the run's .json by cause
# and counted in summary.json (real time, 100 Hz, about 20 s).
viewplan_test_domain(domain)
add_test(NAME robustness_restart_predicted_through
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/robustness/restart_predicted_through.sh"
          "${viewplan_exe}" "${paper_dynamic}" ${domain})
set_tests_properties(robustness_restart_predicted_through PROPERTIES LABELS "dds;robustness"
  TIMEOUT 120)

# S4 in real time with --restarts: an object's planner and the assigner killed and started
# again; the run completes, the planner's task assigned from its last bid meanwhile, the
# assigner resumed from its checkpoint (issue 40, item 2).
viewplan_test_domain(domain)
add_test(NAME robustness_s4_restarts
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/robustness/s4_restarts.sh"
          "${viewplan_exe}" "${PROJECT_SOURCE_DIR}/scenarios/plaza_4_people.yaml" ${domain})
set_tests_properties(robustness_s4_restarts PROPERTIES LABELS "dds;robustness" TIMEOUT 120)

# Hostile MCAP files given to `viewplan replay`: exit 1 or 2 within a second, naming the
# file and the byte.
viewplan_test_domain(domain)
add_test(NAME robustness_hostile_mcap
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/robustness/hostile_mcap.py"
          "${VIEWPLAN_BIN_DIR}" ${domain})
set_tests_properties(robustness_hostile_mcap PROPERTIES LABELS "dds;robustness" TIMEOUT 120)

# Bad command lines: exit code 2 and a line saying what was wrong; --bin-dir-for by service
# or kind, nothing else.
viewplan_test_domain(domain)
add_test(NAME robustness_bad_arguments
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/robustness/bad_arguments.py"
          "${VIEWPLAN_BIN_DIR}" ${domain})
set_tests_properties(robustness_bad_arguments PROPERTIES LABELS robustness TIMEOUT 300)

# Real time: camera, planner and estimator killed in turn and restarted (--restarts).
viewplan_test_domain(domain)
add_test(NAME robustness_restart_services
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/robustness/faults.sh"
          "${viewplan_exe}" "${PROJECT_SOURCE_DIR}/scenarios/paper_dynamic_6.yaml" ${domain})
set_tests_properties(robustness_restart_services PROPERTIES LABELS robustness TIMEOUT 120)

# Delay, reordering, duplication and loss injected (--faults): a lockstep run under them is
# byte for byte the in-process run without; a real-time run that loses measurements
# completes and counts the instants without them.
foreach(mode lockstep realtime)
  viewplan_test_domain(domain)
  add_test(NAME robustness_injected_faults_${mode}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/robustness/injected_faults.sh"
            "${viewplan_exe}" "${paper_dynamic}" ${domain} ${mode})
  set_tests_properties(robustness_injected_faults_${mode} PROPERTIES LABELS robustness TIMEOUT 240)
endforeach()

# A rogue participant writes bad samples on every topic during a lockstep run over DDS.
add_executable(rogue_participant robustness/rogue_participant.cpp)
target_link_libraries(rogue_participant PRIVATE viewplan::runtime CLI11::CLI11)
viewplan_set_warnings(rogue_participant)
viewplan_test_domain(domain)
add_test(NAME robustness_rogue_participant
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/robustness/rogue_participant.sh"
          "${viewplan_exe}" "$<TARGET_FILE:rogue_participant>" "${paper_dynamic}" ${domain})
set_tests_properties(robustness_rogue_participant PROPERTIES LABELS robustness TIMEOUT 240)

# The network (root: ip netns): each service in its own namespace; a link cut for 2 s in
# real time, and 5 % packet loss at the estimator in lockstep.
foreach(mode cut loss)
  viewplan_test_domain(domain)
  add_test(NAME network_${mode}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/lost_link.sh"
            "${viewplan_exe}" "${paper_dynamic}" ${domain} ${domain} ${mode})
  set_tests_properties(network_${mode} PROPERTIES LABELS network TIMEOUT 180)
endforeach()

# Two hosts without multicast (root: ip netns): a router namespace between two host
# namespaces, the services split across them, discovery by this vendor's unicast variant
# (Cyclone: peers; Fast DDS: a discovery server); lockstep, the same bytes as in process.
viewplan_test_domain(domain)
add_test(NAME network_two_hosts
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/two_hosts.sh"
          "${viewplan_exe}" "${paper_dynamic}" ${domain} ${domain} ${VIEWPLAN_DDS})
set_tests_properties(network_two_hosts PROPERTIES LABELS network TIMEOUT 240)

# DDS Security: the same numbers as an open run; strangers and unpermitted writers kept out.
add_executable(security_probe security/security_probe.cpp)
target_link_libraries(security_probe PRIVATE viewplan::runtime CLI11::CLI11)
viewplan_set_warnings(security_probe)
viewplan_test_domain(domain)
add_test(NAME security_profile
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/security/security.sh"
          "${viewplan_exe}" "$<TARGET_FILE:security_probe>" "${paper_dynamic}" ${domain})
set_tests_properties(security_profile PROPERTIES LABELS security TIMEOUT 240)
if(VIEWPLAN_PEER_BUILD)
  # One governance, both vendors: refused, one line saying why (Cyclone 0.10 and Fast DDS
  # 2.9.1 fail each other's handshake; docs/reliability.md); one build as --bin-dir-for runs.
  viewplan_test_domain(domain)
  add_test(NAME security_mixed_vendors_refused
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/security/mixed_vendors.sh"
            "${viewplan_exe}" "${paper_dynamic}" ${domain} "${VIEWPLAN_PEER_BUILD}/bin")
  set_tests_properties(security_mixed_vendors_refused PROPERTIES
    LABELS "security;cross_vendor" TIMEOUT 120)
endif()

# A security profile of --layout network: refused on Fast DDS (one line: why, and what
# instead), run on Cyclone DDS.
viewplan_test_domain(domain)
add_test(NAME security_network_layout
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/security/network_layout.sh"
          "${viewplan_exe}" "${paper_dynamic}" ${domain} ${VIEWPLAN_DDS})
set_tests_properties(security_network_layout PROPERTIES LABELS security TIMEOUT 120)

# The latency benchmark's short run: it must produce its report (label bench; speed is
# measured in docs/benchmarks.md, never judged by a test).
viewplan_test_domain(domain)
add_test(NAME bench_latency_smoke
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/bench/latency_smoke.sh" "${viewplan_exe}" ${domain}
          "${CMAKE_BINARY_DIR}/bench_latency_smoke")
set_tests_properties(bench_latency_smoke PROPERTIES LABELS bench TIMEOUT 180)

# The main job's claim, over DDS: 20 seeds of each strategy, every run its own processes
# (about 30 s each). The paper's gap with the paper's filter (objects taken as static); no
# gap with the matched random walk, the stronger baseline (docs/results.md explains both).
add_test(NAME statistical_compare_dds_paper_dynamic_s3_2x_better
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/statistical/compare_summary_check.py"
          "${viewplan_exe}" "${paper_dynamic}" 20 gap)
add_test(NAME statistical_compare_dds_matched_model_no_gap
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/statistical/compare_summary_check.py"
          "${viewplan_exe}" "${PROJECT_SOURCE_DIR}/scenarios/dynamic_matched_model.yaml" 20 no-gap)
set_tests_properties(statistical_compare_dds_paper_dynamic_s3_2x_better statistical_compare_dds_matched_model_no_gap
  PROPERTIES LABELS statistical TIMEOUT 600)

# `viewplan sweep` for real, over DDS: a small sweep whose summary.json is checked against
# its runs, a point's run against the in-process run of its scenario, bad keys refused.
add_test(NAME integration_sweep_dds_small
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/integration/sweep_check.py"
          "${viewplan_exe}" "${paper_dynamic}")
set_tests_properties(integration_sweep_dds_small PROPERTIES LABELS dds TIMEOUT 300)

# ---------------------------------------------------------------- ROS 2 on the wire
# ros2_listener uses types generated from the upstream ROS 2 .msg files (not from idl/),
# with a second build of the transport around them, and checks a run's ROS 2 topics.
# ROS 2's upstream .msg definitions, which these tests check the project's types against:
# npm's @foxglove/rosmsg-msgs-common (Jazzy's; tests/ros2/upstream/, installed by
# scripts/install-deps.sh) written out as <pkg>/msg/<Type>.msg, or a tree of that layout
# given as VIEWPLAN_ROS2_INTERFACES (an /opt/ros/<distro>/share, say). Without either the
# configure fails: a clone never runs fewer tests than CI without being told.
set(VIEWPLAN_ROS2_INTERFACES "" CACHE PATH
    "Upstream ROS 2 .msg tree (<pkg>/msg/<Type>.msg); empty: npm's, from tests/ros2/upstream")
if(VIEWPLAN_ROS2_INTERFACES)
  set(ros2_interfaces "${VIEWPLAN_ROS2_INTERFACES}")
  if(NOT EXISTS "${ros2_interfaces}/std_msgs/msg/Header.msg")
    message(FATAL_ERROR "VIEWPLAN_ROS2_INTERFACES='${ros2_interfaces}' has no std_msgs/msg/Header.msg")
  endif()
else()
  set(ros2_interfaces "${CMAKE_CURRENT_BINARY_DIR}/ros2_interfaces")
  set(upstream_package "${CMAKE_CURRENT_SOURCE_DIR}/ros2/upstream/node_modules/@foxglove/rosmsg-msgs-common")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               "${CMAKE_CURRENT_SOURCE_DIR}/ros2/upstream_msgs.py"
               "${CMAKE_CURRENT_SOURCE_DIR}/ros2/upstream/package.json")
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/ros2/upstream_msgs.py"
            "${upstream_package}" ros2jazzy "${ros2_interfaces}"
    OUTPUT_QUIET ERROR_VARIABLE upstream_error RESULT_VARIABLE upstream_result)
  if(NOT upstream_result EQUAL 0)
    message(FATAL_ERROR "ROS 2's upstream message definitions are missing: ${upstream_error}")
  endif()
endif()

set(ros2_reference_idl "${CMAKE_CURRENT_BINARY_DIR}/ros2_reference_idl")
file(GLOB_RECURSE upstream_msgs CONFIGURE_DEPENDS "${ros2_interfaces}/*.msg")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${CMAKE_CURRENT_SOURCE_DIR}/ros2/msg_to_idl.py")
execute_process(
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/ros2/msg_to_idl.py"
          "${ros2_interfaces}" "${ros2_reference_idl}"
          geometry_msgs/PoseWithCovarianceStamped geometry_msgs/PoseStamped tf2_msgs/TFMessage
          sensor_msgs/JointState sensor_msgs/CameraInfo sensor_msgs/CompressedImage
          visualization_msgs/MarkerArray
  OUTPUT_VARIABLE ros2_reference_files OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE ros2_reference_result)
if(NOT ros2_reference_result EQUAL 0)
  message(FATAL_ERROR "tests/ros2/msg_to_idl.py failed on ${ros2_interfaces}")
endif()
viewplan_add_wire_types(PREFIX ros2ref_wire IDL_ROOT "${ros2_reference_idl}"
                        FILES ${ros2_reference_files})
viewplan_add_transport(ros2ref_transport WIRE ros2ref_wire)

find_package(Eigen3 REQUIRED NO_MODULE)
include(ViewplanOpenCV)
viewplan_find_opencv(core imgcodecs)
add_executable(ros2_listener ros2/ros2_listener.cpp)
target_link_libraries(ros2_listener PRIVATE ros2ref_transport Eigen3::Eigen CLI11::CLI11
                                            viewplan::opencv_core viewplan::opencv_imgcodecs)
viewplan_set_warnings(ros2_listener)
foreach(strategy S1 S3)
  viewplan_test_domain(domain)
  add_test(NAME ros2_topics_${strategy}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ros2/ros2_topics_test.sh"
            "$<TARGET_FILE:ros2_listener>" "${viewplan_exe}" "${paper_dynamic}" ${strategy}
            ${domain})
  set_tests_properties(ros2_topics_${strategy} PROPERTIES LABELS dds TIMEOUT 180)
endforeach()
# The image model's images as a ROS 2 viewer receives them (PNG, sensor-data QoS): each
# equals the camera's own PNG dump of its instant; the wide lens's distortion in its
# camera_info (tests/integration/image_model_short.yaml).
viewplan_test_domain(domain)
add_test(NAME ros2_images
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ros2/ros2_topics_test.sh"
          "$<TARGET_FILE:ros2_listener>" "${viewplan_exe}"
          "${CMAKE_CURRENT_SOURCE_DIR}/integration/image_model_short.yaml" S3 ${domain} images
          "wide=-0.15,0.03,0.0005,-0.0005,0.0")
set_tests_properties(ros2_images PROPERTIES LABELS dds TIMEOUT 180)
# A replay of a run's run.mcap, received by the same listener (tests/mcap/replay_test.sh).
viewplan_test_domain(domain)
add_test(NAME mcap_replay_to_ros2
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mcap/replay_test.sh"
          "$<TARGET_FILE:ros2_listener>" "${viewplan_exe}" "${paper_dynamic}" ${domain})
set_tests_properties(mcap_replay_to_ros2 PROPERTIES LABELS dds TIMEOUT 180)
add_executable(ros2_teleop ros2/ros2_teleop.cpp)
target_link_libraries(ros2_teleop PRIVATE ros2ref_transport CLI11::CLI11)
viewplan_set_warnings(ros2_teleop)
viewplan_test_domain(domain)
add_test(NAME ros2_external_commands
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ros2/ros2_teleop_test.sh"
          "$<TARGET_FILE:ros2_teleop>" "${viewplan_exe}" "${paper_dynamic}" ${domain})
set_tests_properties(ros2_external_commands PROPERTIES LABELS dds TIMEOUT 120)

# A run as a ROS 2 graph, read as ROS 2's tools read it, by a program on Cyclone's own
# API (tests/foreign/): the type hashes in the endpoints' USER_DATA against its table from
# the upstream .msg files, and the nodes in ros_discovery_info against the built-in topics,
# once per Gid layout (its types from rmw_dds_common's .msg files: foreign/<distro>/). A
# Cyclone build checks its own runs and, with a peer, the Fast DDS build's.
if(VIEWPLAN_DDS STREQUAL "cyclonedds")
  set(graph_checkers "")
  foreach(distro humble jazzy)
    set(out "${CMAKE_CURRENT_BINARY_DIR}/generated/ros2_graph_${distro}")
    set(idl "${CMAKE_CURRENT_SOURCE_DIR}/foreign/${distro}/ParticipantEntitiesInfo.idl")
    add_custom_command(
      OUTPUT "${out}/ParticipantEntitiesInfo.c" "${out}/ParticipantEntitiesInfo.h"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${out}"
      COMMAND "${VIEWPLAN_IDLC}" -o "${out}" "${idl}"
      DEPENDS "${idl}"
      COMMENT "idlc ${distro}'s ros_discovery_info type (tests/foreign)"
      VERBATIM)
    add_executable(ros2_graph_check_${distro} foreign/ros2_graph_check.cpp
                   "${out}/ParticipantEntitiesInfo.c")
    target_include_directories(ros2_graph_check_${distro} PRIVATE "${out}")
    target_link_libraries(ros2_graph_check_${distro}
      PRIVATE ros2ref_wire CycloneDDS::ddsc CLI11::CLI11)
    set_source_files_properties("${out}/ParticipantEntitiesInfo.c" PROPERTIES COMPILE_OPTIONS -w)
    viewplan_set_warnings(ros2_graph_check_${distro})
    list(APPEND graph_checkers "${distro}=$<TARGET_FILE:ros2_graph_check_${distro}>")
  endforeach()
  set(graph_runs "${viewplan_exe}")
  set(graph_labels dds)
  if(VIEWPLAN_PEER_BUILD)
    list(APPEND graph_runs "${VIEWPLAN_PEER_BUILD}/bin/viewplan")
    list(APPEND graph_labels cross_vendor)
  endif()
  viewplan_test_domain(domain)
  add_test(NAME foreign_ros2_graph
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/foreign/ros2_graph_test.sh"
            "${paper_dynamic}" ${domain} ${graph_checkers} -- ${graph_runs})
  set_tests_properties(foreign_ros2_graph PROPERTIES LABELS "${graph_labels}" TIMEOUT 400)

  # ROS 2's discovery variables honoured by the same runs (root: ip netns): LOCALHOST
  # with ROS_DOMAIN_ID in a network namespace with only loopback up, and OFF.
  viewplan_test_domain(domain)
  add_test(NAME network_ros2_discovery_settings
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/ros_discovery_settings.sh"
            "$<TARGET_FILE:ros2_graph_check_jazzy>" "${paper_dynamic}" ${domain} ${domain}
            ${graph_runs})
  set_tests_properties(network_ros2_discovery_settings PROPERTIES LABELS "network;${graph_labels}"
                       TIMEOUT 400)

  # run.mcap of S1 and S3 runs of both vendors' builds, read in Node by @mcap/core and
  # @foxglove's ROS 2 decoders, checked against the runs' CSVs (tests/mcap/).
  viewplan_test_domain(domain)
  add_test(NAME mcap_recording_read_by_foxglove
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mcap/mcap_recording_test.sh"
            "${paper_dynamic}" ${domain} ${graph_runs})
  set_tests_properties(mcap_recording_read_by_foxglove PROPERTIES LABELS "${graph_labels}" TIMEOUT 300)
endif()

# The ROS 2 type hashes generated from idl/ are ROS 2's: its published values, and an
# independent computation from the upstream .msg files.
add_test(NAME lint_ros2_type_hashes
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/idl/type_hash_test.py"
          "${PROJECT_SOURCE_DIR}" "${ros2_interfaces}")
set_tests_properties(lint_ros2_type_hashes PROPERTIES LABELS lint TIMEOUT 60)

# The ROS 2 interface package and idl/ agree field for field (both parsed).
add_test(NAME lint_ros2_interface_package_matches_idl
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/ros2/interface_package_test.py"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(lint_ros2_interface_package_matches_idl PROPERTIES LABELS lint TIMEOUT 60)

# ROS 2's own IDL tooling (Debian's python3-rosidl, rosidl-generator-c-cpp: Humble's 3.3.1)
# on the interface package: rosidl's .msg -> IDL and parser against idl/, and its C
# generator's code compiled and run. Debian's python3, where python3-rosidl is installed.
add_test(NAME lint_ros2_rosidl_tooling
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/ros2/rosidl_check.py"
          "${PROJECT_SOURCE_DIR}" "${ros2_interfaces}")
set_tests_properties(lint_ros2_rosidl_tooling PROPERTIES LABELS lint TIMEOUT 120)

# The RViz 2 and Foxglove configurations (ros2/) look at what a run publishes.
add_test(NAME lint_ros2_viewer_configs
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/ros2/viewer_config_test.py"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(lint_ros2_viewer_configs PROPERTIES LABELS lint TIMEOUT 60)
