# Stand-alone clang build of the deck fuzz harness (tests/fuzz/CMakeLists.txt starts it as an
# ExternalProject; tools/fuzz/run documents a direct use). It compiles only what reading and model
# building need (src/core, src/kernels, src/keyword, src/model), from the modules' own
# CMakeLists.txt, with libFuzzer, ASan and UBSan (UBSan reports abort, so they are findings).
cmake_minimum_required(VERSION 3.21)
project(pontoon_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_filename_component(PONTOON_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
# The modules' CMakeLists.txt name their include directory through PROJECT_SOURCE_DIR.
set(PROJECT_SOURCE_DIR "${PONTOON_SOURCE_DIR}")
set(PONTOON_KEYWORD_DIR "${PONTOON_SOURCE_DIR}/keywords")
list(APPEND CMAKE_MODULE_PATH "${PONTOON_SOURCE_DIR}/tools/cmake")
include(pontoon_warnings)

set(PONTOON_FUZZ_FLAGS -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined
    -fno-sanitize-recover=undefined)
# Every module is instrumented for coverage; only the harness gets libFuzzer's main.
add_compile_options(${PONTOON_FUZZ_FLAGS} -fsanitize=fuzzer-no-link -Wno-unknown-warning-option)
add_link_options(-fsanitize=address,undefined)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)

foreach(m core kernels keyword model)
  add_subdirectory("${PONTOON_SOURCE_DIR}/src/${m}" "${CMAKE_BINARY_DIR}/src/${m}")
endforeach()

add_executable(fuzz_deck fuzz_deck.cpp)
target_link_libraries(fuzz_deck PRIVATE pontoon_model)
target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
pontoon_set_warnings(fuzz_deck)
