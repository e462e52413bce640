# PANELSIM_SANITIZE: build everything (libraries, panelsim, tests, benchmarks) under sanitizers.
#   ""                   off (the default)
#   "thread"             ThreadSanitizer
#   "address,undefined"  AddressSanitizer + UndefinedBehaviorSanitizer, no recovery: the first
#                        finding ends the program with a report and a failing status
#   "undefined"          UndefinedBehaviorSanitizer alone, no recovery (the fuzzers' long runs)
# Use a build folder of its own: cmake -S . -B build-asan -DPANELSIM_SANITIZE=address,undefined
# Runtime options and the suppressions for third-party findings: tests/sanitizers/ (DEVELOPERS.md).
set(PANELSIM_SANITIZE "" CACHE STRING "Sanitizers: empty (off), thread, address,undefined or undefined")
set_property(CACHE PANELSIM_SANITIZE PROPERTY STRINGS "" "thread" "address,undefined" "undefined")
if(PANELSIM_SANITIZE)
  if(NOT PANELSIM_SANITIZE MATCHES "^(thread|address,undefined|undefined)$")
    message(FATAL_ERROR "PANELSIM_SANITIZE must be empty, thread, address,undefined or undefined, got '${PANELSIM_SANITIZE}'")
  endif()
  add_compile_options(-fsanitize=${PANELSIM_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${PANELSIM_SANITIZE})
  if(PANELSIM_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=all)
    add_link_options(-fno-sanitize-recover=all)
  endif()
  if(PANELSIM_SANITIZE STREQUAL "address,undefined")
    # What a program built without the sanitizers (Debian's python3) must load first to load an
    # instrumented library: GCC's shared AddressSanitizer runtime (the Python module's tests
    # preload it, python/CMakeLists.txt), and libstdc++ with it: python3 does not link libstdc++,
    # so without it ASan finds no __cxa_throw to forward to when it starts, and the first C++
    # exception (a located error raised for Python) aborts with "CHECK failed: ... real___cxa_throw".
    # None with clang, whose runtime is static.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                      OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6
                      OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(PANELSIM_SANITIZER_PRELOAD "${asan_runtime}:${cxx_runtime}")  # LD_PRELOAD's list, in order
    endif()
  endif()
endif()
