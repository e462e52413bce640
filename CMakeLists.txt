cmake_minimum_required(VERSION 3.22)
project(panelsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/Sanitizers.cmake)
include(cmake/Fuzzing.cmake)

option(PANELSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PANELSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# --- third-party libraries: Debian 12 packages (scripts/setup.sh installs them) ---
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Bullet in double precision (../shared/FACTS.md: in single precision the connector escaped its
# socket). Debian's float64 config names relative paths and plain library names.
find_package(Bullet REQUIRED CONFIG CONFIGS BulletConfig-float64.cmake)
add_library(panelsim_bullet INTERFACE)
target_include_directories(panelsim_bullet SYSTEM INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_compile_definitions(panelsim_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(panelsim_bullet INTERFACE BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d aruco)  # no imgcodecs: sensing writes PNGs with libpng
find_package(PNG REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(ompl 1.5 REQUIRED)  # its config adds Boost serialization/filesystem/system and libode

include(cmake/Layers.cmake)

# Each layer is one static library; the dependencies named here are the only ones it may use
# (../shared/DESIGN.md, "Layers"). tests/layer_rules.cmake checks the #includes agree.
panelsim_layer(core     LIBS Eigen3::Eigen yaml-cpp)
panelsim_layer(model    LAYERS core LIBS ${urdfdom_LIBRARIES} assimp::assimp)
target_include_directories(panelsim_model SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
panelsim_layer(physics  LAYERS model LIBS panelsim_bullet)
panelsim_layer(sensing  LAYERS model LIBS ${OpenCV_LIBS} PNG::PNG)
target_include_directories(panelsim_sensing SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
panelsim_layer(control  LAYERS model)
panelsim_layer(planning LAYERS model LIBS fcl ${OMPL_LIBRARIES})
target_include_directories(panelsim_planning SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
panelsim_layer(sim      LAYERS physics sensing)
# mission includes one header of sim, the RobotPort interface (header only), and links no sim.
panelsim_layer(mission  LAYERS control planning)
panelsim_layer(trial    LAYERS mission sim LIBS Threads::Threads)
panelsim_layer(study    LAYERS trial LIBS nlohmann_json::nlohmann_json)
panelsim_layer(replay   LAYERS sim LIBS nlohmann_json::nlohmann_json)

file(GLOB PANELSIM_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(panelsim ${PANELSIM_CLI_SOURCES})
target_link_libraries(panelsim PRIVATE panelsim_study panelsim_replay nlohmann_json::nlohmann_json CLI11::CLI11)
panelsim_warnings(panelsim)
include(cmake/Package.cmake)  # libpanelsim.so and what `cmake --install` writes

if(PANELSIM_BUILD_TESTS)
  enable_testing()
  # Each build tree's tests write their scratch files (temp_directory_path) under its own tmp/, so
  # two suites run at once (the Release and the sanitizer build, two worktrees) never share a file.
  # ctest reads this before it starts a test; the tests inherit its environment.
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/tmp)
  file(WRITE ${PROJECT_BINARY_DIR}/test_tmpdir.cmake "set(ENV{TMPDIR} \"${PROJECT_BINARY_DIR}/tmp\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${PROJECT_BINARY_DIR}/test_tmpdir.cmake)
  add_subdirectory(tests)
endif()
if(PANELSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(PANELSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Under sanitizers only where their runtime can be preloaded into Debian's python3, which cannot
# load an instrumented module otherwise (GCC's address,undefined: cmake/Sanitizers.cmake).
if(PANELSIM_SANITIZE AND NOT PANELSIM_SANITIZER_PRELOAD)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(PANELSIM_BUILD_PYTHON "Build the Python module (pybind11) into build/python" ${python_default})
if(PANELSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
