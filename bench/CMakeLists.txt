# Google Benchmark programs, one per layer that has speed goals. Speed goals live here, never in tests.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE panelsim_study panelsim_replay benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE PANELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  panelsim_warnings(${name})
endforeach()

# A program that prints figures rather than timing code: the coverage of edge's interval on
# simulated truth curves.
add_executable(edge_interval_coverage edge_interval_coverage.cpp)
target_link_libraries(edge_interval_coverage PRIVATE panelsim_study)
panelsim_warnings(edge_interval_coverage)
