# The installed package: `cmake --install build --prefix P` writes
#   P/lib/libpanelsim.so                   every layer in one shared library
#   P/include/panelsim/<layer>/*.hpp       the layers' headers
#   P/share/panelsim/                      worlds (with robots), meshes, planners, plot scripts, replay page
#   P/lib/cmake/panelsim/                  find_package(panelsim) -> panelsim::panelsim
#   P/bin/panelsim                         the command line
# An outside project includes <panelsim/trial/...>; the headers keep including each other by
# "layer/x.hpp", so the package puts both include/ and include/panelsim on the include path
# (DEVELOPERS.md, "The installed package").
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PANELSIM_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/panelsim)
set(PANELSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/panelsim)

# The library finds its installed data relative to its own file (core/data_dir.hpp), so the
# install prefix can be chosen at install time and moved later.
file(RELATIVE_PATH lib_to_data /p/${CMAKE_INSTALL_LIBDIR} /p/${PANELSIM_INSTALL_DATADIR})
file(RELATIVE_PATH bin_to_data /p/${CMAKE_INSTALL_BINDIR} /p/${PANELSIM_INSTALL_DATADIR})
target_compile_definitions(panelsim_core PRIVATE PANELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PANELSIM_LIB_TO_DATA="${lib_to_data}" PANELSIM_BIN_TO_DATA="${bin_to_data}")

# libpanelsim.so: the objects of every layer (static libraries of position-independent code),
# linked against the layers' third-party libraries. The CLI and the tests keep the static layers.
get_property(layer_targets GLOBAL PROPERTY PANELSIM_LAYER_TARGETS)
set(layer_objects)
foreach(layer ${layer_targets})
  list(APPEND layer_objects $<TARGET_OBJECTS:${layer}>)
endforeach()
add_library(panelsim_library SHARED ${layer_objects})
target_link_libraries(panelsim_library PRIVATE ${layer_targets} PUBLIC Eigen3::Eigen)
target_include_directories(panelsim_library PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/panelsim>)
set_target_properties(panelsim_library PROPERTIES OUTPUT_NAME panelsim EXPORT_NAME panelsim
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
add_library(panelsim::panelsim ALIAS panelsim_library)

install(TARGETS panelsim_library EXPORT panelsimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS panelsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer ${layer_targets})
  string(REGEX REPLACE "^panelsim_" "" folder ${layer})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/panelsim/${folder}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/worlds ${PROJECT_SOURCE_DIR}/meshes ${PROJECT_SOURCE_DIR}/planners
        DESTINATION ${PANELSIM_INSTALL_DATADIR})
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_run.py ${PROJECT_SOURCE_DIR}/scripts/plot_study.py
              ${PROJECT_SOURCE_DIR}/scripts/plot_edge.py ${PROJECT_SOURCE_DIR}/scripts/plot_benchmark.py
        DESTINATION ${PANELSIM_INSTALL_DATADIR}/scripts)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/replay DESTINATION ${PANELSIM_INSTALL_DATADIR}/web)
# three.js, which every replay page inlines: where scripts/setup.sh has installed it.
set(three ${PROJECT_SOURCE_DIR}/web/node_modules/three)
install(FILES ${three}/build/three.core.js ${three}/build/three.module.js DESTINATION ${PANELSIM_INSTALL_DATADIR}/web/node_modules/three/build OPTIONAL)
install(FILES ${three}/examples/jsm/controls/OrbitControls.js DESTINATION ${PANELSIM_INSTALL_DATADIR}/web/node_modules/three/examples/jsm/controls OPTIONAL)

install(EXPORT panelsimTargets NAMESPACE panelsim:: DESTINATION ${PANELSIM_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/panelsimConfig.cmake.in ${PROJECT_BINARY_DIR}/panelsimConfig.cmake
  INSTALL_DESTINATION ${PANELSIM_INSTALL_CMAKEDIR} PATH_VARS PANELSIM_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/panelsimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/panelsimConfig.cmake ${PROJECT_BINARY_DIR}/panelsimConfigVersion.cmake
        DESTINATION ${PANELSIM_INSTALL_CMAKEDIR})
