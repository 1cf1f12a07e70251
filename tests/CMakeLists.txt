# Test suites, one folder per module or purpose. Labels: unit keyword model verification
# consistency lint fuzz (default ctest) and slow / benchmark (run with -L, see docs/testing.md).
include(GoogleTest)
set(PONTOON_TEST_DIRS unit/core unit/kernels unit/keyword unit/model unit/state unit/fem unit/sph unit/rigid
    unit/contact unit/coupling unit/engine unit/io keywords cli verification consistency lint tools fuzz)
foreach(d IN LISTS PONTOON_TEST_DIRS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
