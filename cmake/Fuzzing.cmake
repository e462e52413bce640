# PANELSIM_FUZZ: build the libFuzzer targets of tests/fuzz (scripts/fuzz.sh). Needs clang (Debian's
# clang and libfuzzer-14-dev) and PANELSIM_SANITIZE=address,undefined, so that what a fuzzer finds
# is reported at once, or =undefined alone for long runs (scripts/fuzz.sh's FUZZ_SANITIZE: several
# times the executions a second; the corpus is then replayed under both). Every library is instrumented for coverage (-fsanitize=fuzzer-no-link);
# only the targets link libFuzzer's main.
option(PANELSIM_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(PANELSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PANELSIM_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT PANELSIM_SANITIZE STREQUAL "address,undefined" AND NOT PANELSIM_SANITIZE STREQUAL "undefined")
    message(FATAL_ERROR "PANELSIM_FUZZ needs -DPANELSIM_SANITIZE=address,undefined (or =undefined for long runs)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
