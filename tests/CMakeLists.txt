find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer, mirroring src/<layer>/x.cpp with tests/<layer>/x_test.cpp. Each links
# only its own layer, so a control or mission test never needs Bullet.
function(panelsim_layer_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${layer} ${sources} ${ARGN})
  target_link_libraries(test_${layer} PRIVATE panelsim_${layer} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${layer} PRIVATE
    PANELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PANELSIM_BINARY="$<TARGET_FILE:panelsim>")
  panelsim_warnings(test_${layer})
  # The layer as a label: CI runs some layers' tests under the sanitizers (ctest -L).
  gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${layer})
endfunction()

foreach(layer core model physics sensing control planning sim mission trial study)
  panelsim_layer_tests(${layer})
endforeach()
# The tests read PNGs back with OpenCV's imgcodecs, which the project itself does not link (it
# writes them with libpng): a second library reading what the first wrote.
target_link_libraries(test_sensing PRIVATE opencv_imgcodecs)

# The visual kinematic controller fed by the sensing layer's detections: two layers that no layer
# links together (the sim clock will), so their test has a binary of its own. No Bullet.
file(GLOB vision_loop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vision_loop/*_test.cpp)
add_executable(test_vision_loop ${vision_loop_sources})
target_link_libraries(test_vision_loop PRIVATE panelsim_sensing panelsim_control GTest::gtest GTest::gtest_main)
target_include_directories(test_vision_loop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_vision_loop PRIVATE PANELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
panelsim_warnings(test_vision_loop)
gtest_discover_tests(test_vision_loop DISCOVERY_TIMEOUT 60)

# The replay layer. Its page test opens the replay.html of real runs (made by the fixtures below)
# in Debian's headless Chromium, driven by playwright-core (web/node_modules, scripts/setup.sh).
file(GLOB replay_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/replay/*_test.cpp)
add_executable(test_replay ${replay_sources})
target_link_libraries(test_replay PRIVATE panelsim_replay opencv_imgcodecs GTest::gtest GTest::gtest_main)
target_include_directories(test_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(PANELSIM_REPLAY_RUNS ${CMAKE_CURRENT_BINARY_DIR}/replay_runs)
target_compile_definitions(test_replay PRIVATE PANELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PANELSIM_REPLAY_RUNS="${PANELSIM_REPLAY_RUNS}")
add_dependencies(test_replay panelsim)
panelsim_warnings(test_replay)
gtest_discover_tests(test_replay DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED replay_runs)
# The runs whose pages it opens: both tasks; the valve with the belief equal to the encoders
# (--no-vkc), right and 5° off on every joint (that one fails its task: only its page counts).
foreach(run "both|--task both"
            "calibrated|--task valve --no-vkc"
            "miscalibrated|--task valve --no-vkc --set arm.encoders.offset=5deg --time-limit 12")
  string(REPLACE "|" ";" parts "${run}")
  list(GET parts 0 name)
  list(GET parts 1 options)
  add_test(NAME replay_run_${name}
           COMMAND sh -c "rm -rf '${PANELSIM_REPLAY_RUNS}/${name}'; '$<TARGET_FILE:panelsim>' run ${options} --out '${PANELSIM_REPLAY_RUNS}/${name}' >/dev/null; test -s '${PANELSIM_REPLAY_RUNS}/${name}/replay.html'")
  set_tests_properties(replay_run_${name} PROPERTIES FIXTURES_SETUP replay_runs)
endforeach()

# The two collision worlds side by side: the physics' (Bullet, with the referee that reads it) and
# the planner's (FCL), which no layer links together. Each layer's rules hold inside its own code.
file(GLOB cross_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cross/*_test.cpp)
add_executable(test_cross ${cross_sources})
target_link_libraries(test_cross PRIVATE panelsim_sim panelsim_planning GTest::gtest GTest::gtest_main)
target_include_directories(test_cross PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_cross PRIVATE PANELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
panelsim_warnings(test_cross)
gtest_discover_tests(test_cross DISCOVERY_TIMEOUT 60)

# The CLI is tested on the built binary.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
add_executable(test_cli ${cli_sources})
target_link_libraries(test_cli PRIVATE panelsim_core nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_include_directories(test_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_cli PRIVATE PANELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PANELSIM_BINARY="$<TARGET_FILE:panelsim>")
add_dependencies(test_cli panelsim)
panelsim_warnings(test_cli)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)

# The layer rules of ../shared/DESIGN.md, checked on the #includes of every source file; and the
# same check refusing a tree of deliberate violations (tests/layer_fixtures), each with its message.
add_test(NAME layer_rules COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_rules.cmake)
set(layer_fixture_check ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layer_fixtures -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_rules.cmake)
foreach(case
    "direct_truth=control/reads_the_truth.cpp: the robot's side \\(control\\) reaches the truth's model/true_state.hpp"
    "planning_world=planning/plans_on_the_truth.cpp: the robot's side \\(planning\\) reaches the truth's model/world.hpp"
    "transitive_deviations=mission/sneaks_a_deviation.cpp: the robot's side \\(mission\\) reaches the truth's model/deviations.hpp \\(model/harmless_looking.hpp > model/deviations.hpp\\)"
    "sim_header=mission/runs_the_simulation.cpp: layer mission may not include sim/simulation.hpp")
  string(FIND "${case}" "=" eq)
  string(SUBSTRING "${case}" 0 ${eq} name)
  math(EXPR start "${eq} + 1")
  string(SUBSTRING "${case}" ${start} -1 expected)
  add_test(NAME layer_rules_reject_${name} COMMAND ${layer_fixture_check})
  set_tests_properties(layer_rules_reject_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endforeach()
add_test(NAME layer_rules_fixture_port COMMAND ${layer_fixture_check})
set_tests_properties(layer_rules_fixture_port PROPERTIES PASS_REGULAR_EXPRESSION "layer rules broken" FAIL_REGULAR_EXPRESSION "talks_to_the_port")

# scripts/study_slurm.sh on a one-node Slurm that each test starts and stops (needs root and
# Debian's slurm-wlm and munge, else skipped). One at a time: the daemons use fixed ports.
foreach(mode merge requeue)
  add_test(NAME study_slurm_${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/study_slurm_test.sh ${mode} $<TARGET_FILE:panelsim>)
  set_tests_properties(study_slurm_${mode} PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK slurm TIMEOUT 1800)
endforeach()

# The installed package from an outside project (examples/): installed into a scratch prefix in
# the build tree, the examples built against it and run (not under sanitizers: an instrumented
# libpanelsim.so needs its runtime loaded first in the examples).
if(NOT PANELSIM_SANITIZE)
  add_test(NAME install_examples COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_examples PROPERTIES TIMEOUT 900 RESOURCE_LOCK install_prefix)
endif()
