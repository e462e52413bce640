# The Python module `panelsim` (pybind11 over libpanelsim.so): the package in build/python/panelsim
# (PYTHONPATH=build/python), installed to <prefix>/lib/python3/dist-packages/panelsim. Built for
# Debian's /usr/bin/python3, never the python3 first on PATH.
set(Python_EXECUTABLE /usr/bin/python3)
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(package_dir ${PROJECT_BINARY_DIR}/python/panelsim)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(panelsim_python MODULE ${sources})
target_link_libraries(panelsim_python PRIVATE panelsim_library)
panelsim_warnings(panelsim_python)

set(PANELSIM_INSTALL_PYTHONDIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
file(RELATIVE_PATH module_to_lib /p/${PANELSIM_INSTALL_PYTHONDIR}/panelsim /p/${CMAKE_INSTALL_LIBDIR})
set_target_properties(panelsim_python PROPERTIES OUTPUT_NAME _panelsim LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  INSTALL_RPATH "$ORIGIN/${module_to_lib}")
file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/panelsim/*.py)
foreach(file ${python_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()

install(TARGETS panelsim_python LIBRARY DESTINATION ${PANELSIM_INSTALL_PYTHONDIR}/panelsim)
install(FILES ${python_files} DESTINATION ${PANELSIM_INSTALL_PYTHONDIR}/panelsim)

if(PANELSIM_BUILD_TESTS)
  # tests/python/test_<x>.py mirror python/src/<x>.cpp, one CTest each (so that -j runs them side
  # by side); pytest from Debian's python3-pytest.
  set(environment "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PANELSIM_BINARY=$<TARGET_FILE:panelsim>")
  if(PANELSIM_SANITIZER_PRELOAD)
    # The sanitizer build: python3 loads the AddressSanitizer runtime first. Without leak
    # detection: CPython does not free its own objects at exit (`import json, numpy` alone leaves
    # 206 KB in 218 blocks), and every stack of a leak starts in the interpreter, so no suppression
    # could keep the library's leaks apart from python's; the C++ tests check the library's.
    list(APPEND environment "LD_PRELOAD=${PANELSIM_SANITIZER_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  file(GLOB python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(test ${python_tests})
    get_filename_component(name ${test} NAME_WE)
    string(REGEX REPLACE "^test_" "python_" name ${name})
    add_test(NAME ${name} COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${test} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${environment}")
  endforeach()
endif()
