# Fuzzing of the deck reader and model builder (label fuzz, docs/testing.md). The harness needs
# clang's libFuzzer, so it is built as a separate clang tree (harness/, an ExternalProject) over
# src/core, src/kernels, src/keyword and src/model only, with ASan and UBSan.
#   PONTOON_FUZZ=AUTO  build and test it when clang++ with libFuzzer is found (default)
#   PONTOON_FUZZ=ON    same, and a missing clang++/libFuzzer is a configure error
#   PONTOON_FUZZ=OFF   skip it
set(PONTOON_FUZZ AUTO CACHE STRING "Build the libFuzzer deck harness and its tests (AUTO, ON, OFF)")
set_property(CACHE PONTOON_FUZZ PROPERTY STRINGS AUTO ON OFF)
set(PONTOON_FUZZ_SECONDS 120 CACHE STRING "Fuzzing time of the fuzz_deck test, in seconds")

if(PONTOON_FUZZ STREQUAL "OFF")
  return()
endif()

find_program(PONTOON_CLANGXX NAMES clang++ clang++-14 clang++-15 clang++-16 clang++-17 clang++-18 clang++-19)
# Probed until it succeeds (a success is cached), so installing libFuzzer later is noticed.
if(PONTOON_CLANGXX AND NOT PONTOON_LIBFUZZER_OK)
  set(_probe "${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe")
  file(WRITE "${_probe}.cpp"
       "#include <cstddef>\n#include <cstdint>\n"
       "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND "${PONTOON_CLANGXX}" -fsanitize=fuzzer,address,undefined "${_probe}.cpp" -o "${_probe}"
                  RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(_rc EQUAL 0)
    set(PONTOON_LIBFUZZER_OK TRUE CACHE INTERNAL "clang++ links -fsanitize=fuzzer,address,undefined")
  endif()
endif()

if(NOT PONTOON_CLANGXX OR NOT PONTOON_LIBFUZZER_OK)
  set(_why "clang++ with libFuzzer (Debian: clang libclang-rt-dev) not found")
  if(PONTOON_FUZZ STREQUAL "ON")
    message(FATAL_ERROR "PONTOON_FUZZ=ON: ${_why}")
  endif()
  message(STATUS "fuzz tests skipped: ${_why}")
  return()
endif()

include(ExternalProject)
set(_fuzz_bin "${CMAKE_CURRENT_BINARY_DIR}/harness-build")
set(_fuzz_args -DCMAKE_CXX_COMPILER=${PONTOON_CLANGXX})
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND _fuzz_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
# BUILD_ALWAYS: the sub-build's own dependency scan decides what to recompile after a change.
ExternalProject_Add(fuzz_deck_harness
  SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/harness"
  BINARY_DIR "${_fuzz_bin}"
  CMAKE_ARGS ${_fuzz_args}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  USES_TERMINAL_BUILD OFF)

set(_run "${PROJECT_SOURCE_DIR}/tools/fuzz/run")
# Mutated decks for PONTOON_FUZZ_SECONDS: fails on any crash, leak, hang (10 s per input),
# out-of-memory (2 GB) or sanitizer report; the reproducer is left in fuzz-work/artifacts.
add_test(NAME fuzz_deck
  COMMAND "${_run}" --binary "${_fuzz_bin}/fuzz_deck" --time ${PONTOON_FUZZ_SECONDS}
          --work "${CMAKE_CURRENT_BINARY_DIR}/fuzz-work")
math(EXPR _timeout "${PONTOON_FUZZ_SECONDS} + 240")
set_tests_properties(fuzz_deck PROPERTIES LABELS fuzz TIMEOUT ${_timeout})
# Every input of regressions/ (minimized reproducers of past findings) runs clean.
add_test(NAME fuzz_regressions
  COMMAND "${_run}" --binary "${_fuzz_bin}/fuzz_deck" --replay "${CMAKE_CURRENT_SOURCE_DIR}/regressions")
set_tests_properties(fuzz_regressions PROPERTIES LABELS fuzz TIMEOUT 600)
