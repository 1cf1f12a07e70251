cmake_minimum_required(VERSION 3.21)
project(pontoon VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PONTOON_NATIVE "Tune for the build machine (-march=native); off by default so binaries run on any x86-64" OFF)
option(PONTOON_BUILD_TESTS "Build the test suite" ON)
option(PONTOON_SLOW_TESTS "Also register the long validation runs (label slow; see docs/testing.md)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/tools/cmake)
include(pontoon_warnings)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

if(PONTOON_NATIVE)
  add_compile_options(-march=native)
endif()

# The keyword schema directory is found at run time next to the executable's
# source tree (build) or through PONTOON_KEYWORDS; see docs/input-format.md.
set(PONTOON_KEYWORD_DIR "${CMAKE_CURRENT_SOURCE_DIR}/keywords")

add_subdirectory(src)

if(PONTOON_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
