# libFuzzer targets for the readers of user files (scripts/fuzz.sh configures, builds and runs
# them; DEVELOPERS.md, "Fuzzing"). Needs clang: cmake/Fuzzing.cmake instruments every library for
# coverage. A target links only the layers its reader lives in; the study reader is compiled in
# from its source file, so that the fuzz build compiles core, model and planning and no more.
function(panelsim_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzz.cpp fuzz_support.cpp ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_compile_definitions(fuzz_${name} PRIVATE PANELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  panelsim_warnings(fuzz_${name})
  add_dependencies(fuzzers fuzz_${name})
endfunction()

add_custom_target(fuzzers)
panelsim_fuzzer(world_yaml LIBS panelsim_model)
panelsim_fuzzer(study SOURCES ${PROJECT_SOURCE_DIR}/src/study/study_spec.cpp LIBS panelsim_model)
panelsim_fuzzer(planner_set LIBS panelsim_planning)
panelsim_fuzzer(trajectory_csv LIBS panelsim_planning)
panelsim_fuzzer(urdf LIBS panelsim_model)
panelsim_fuzzer(mesh LIBS panelsim_model)
