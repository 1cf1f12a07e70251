# FE verification decks (decks/verification) against exact or published answers. Each test < 30 s.
add_executable(test_verification test_verification.cpp)
target_link_libraries(test_verification PRIVATE pontoon_engine pontoon_fem pontoon_rigid pontoon_model pontoon_keyword
                      pontoon_kernels GTest::gtest_main)
target_compile_definitions(test_verification PRIVATE PONTOON_VERIFICATION_DECKS="${PROJECT_SOURCE_DIR}/decks/verification")
pontoon_set_warnings(test_verification)
# One thread: the decks are small, and on a shared machine OpenMP barriers cost more than they save.
gtest_discover_tests(test_verification PROPERTIES LABELS verification TIMEOUT 120 ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The same decks through the command line: exit status 0 and the output files a reader opens.
if(TARGET pontoon)
  foreach(deck rigid_throw eos_gruneisen_hertel patch_uniaxial_strain)
    add_test(NAME verification_cli_${deck}
             COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
                     $<TARGET_FILE:pontoon> run ${PROJECT_SOURCE_DIR}/decks/verification/${deck}/${deck}.k
                     -o ${CMAKE_CURRENT_BINARY_DIR}/cli_${deck} --quiet)
    set_tests_properties(verification_cli_${deck} PROPERTIES LABELS verification TIMEOUT 60)
  endforeach()
endif()

# Short 2-D wedge water entry (2 mm particles, 15 ms) against Sydow: energy balance, no leak,
# peak force and penetration bounds (docs/validation.md, "Short 2-D wedge in ctest").
if(TARGET pontoon)
  add_test(NAME wedge_short_2d
           COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
                   /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_wedge.py $<TARGET_FILE:pontoon>
                   ${PROJECT_SOURCE_DIR}/decks/verification/wedge_short_2d/wedge_short_2d.k
                   ${CMAKE_CURRENT_BINARY_DIR}/wedge_short_2d)
  set_tests_properties(wedge_short_2d PROPERTIES LABELS verification TIMEOUT 900)
endif()

# Every committed wedge deck runs (decks/wedge): 20 cycles of each 2-D deck from the deck as
# committed, normal termination and a finite, balanced glstat; the 3-D decks (up to 1.24 million
# particles, minutes) in the slow suite with 5 cycles each.
if(TARGET pontoon)
  file(GLOB wedge_decks_2d ${PROJECT_SOURCE_DIR}/decks/wedge/*_2d.k)
  file(GLOB wedge_decks_3d ${PROJECT_SOURCE_DIR}/decks/wedge/*_3d.k)
  add_test(NAME wedge_decks_2d_run
           COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
                   /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_decks.py $<TARGET_FILE:pontoon>
                   ${CMAKE_CURRENT_BINARY_DIR}/wedge_decks_2d 20 ${wedge_decks_2d})
  set_tests_properties(wedge_decks_2d_run PROPERTIES LABELS verification TIMEOUT 900)
  if(PONTOON_SLOW_TESTS)
    add_test(NAME slow.wedge_decks_3d_run
             COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
                     /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_decks.py $<TARGET_FILE:pontoon>
                     ${CMAKE_CURRENT_BINARY_DIR}/wedge_decks_3d 5 ${wedge_decks_3d})
    set_tests_properties(slow.wedge_decks_3d_run PROPERTIES LABELS slow TIMEOUT 3600)
  endif()
endif()
