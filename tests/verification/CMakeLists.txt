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

# Classic shell benchmarks (docs/validation.md, "Shell benchmarks"): tools/shell_deck writes the
# deck and its sidecar, check_shell.py runs it and compares the sidecar's statistic with its
# reference, and checks the energy ratio (1 +- 1 %) and the hourglass energy (< 5 % of the
# largest internal energy). Static cases are slow ramps with a hold (the mean over the hold is
# compared) at --load-factor 0.01: the references are linear answers, the explicit run is
# geometrically nonlinear. Each < 10 s on one core unless said.
# Tests that assert a goal the element does not reach yet are DISABLED with the label known_gap
# and the measured figure (docs/validation.md lists the command to run them).
if(TARGET pontoon)
  function(pontoon_shell_benchmark name tol)
    cmake_parse_arguments(SB "GAP;SLOW" "" "DRIVER;DECK" ${ARGN})
    if(SB_SLOW)
      if(NOT PONTOON_SLOW_TESTS)
        return()
      endif()
      set(name slow.${name})
    endif()
    add_test(NAME ${name}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_shell.py $<TARGET_FILE:pontoon>
                     ${CMAKE_CURRENT_BINARY_DIR}/${name} --tol ${tol} ${SB_DRIVER} -- ${SB_DECK})
    if(SB_SLOW)
      set_tests_properties(${name} PROPERTIES LABELS "verification;slow" TIMEOUT 600)
    elseif(SB_GAP)
      set_tests_properties(${name} PROPERTIES LABELS "verification;known_gap" TIMEOUT 300 DISABLED TRUE)
    else()
      set_tests_properties(${name} PROPERTIES LABELS verification TIMEOUT 120)
    endif()
  endfunction()
  set(lin --load-factor 0.01)
  # MacNeal-Harder straight cantilever 6 x 1, measured: regular mesh shear -0.71 % (IHQ 1,
  # LS-DYNA's default), -1.05 % (IHQ 4); moment -0.01 % (IHQ 1; also 2 threads, bit-identical
  # nodout and glstat), -0.24 % (IHQ 4); trapezoidal mesh shear -0.70 %, moment -0.01 %;
  # parallelogram (45 deg) shear -0.71 %.
  pontoon_shell_benchmark(shell_mh_cantilever_shear 0.03 DECK cantilever --load shear ${lin})
  pontoon_shell_benchmark(shell_mh_cantilever_shear_ihq4 0.03 DECK cantilever --load shear --hourglass 4 ${lin})
  pontoon_shell_benchmark(shell_mh_cantilever_moment 0.03 DRIVER --identical DECK cantilever --load moment ${lin})
  pontoon_shell_benchmark(shell_mh_cantilever_moment_ihq4 0.03 DECK cantilever --load moment --hourglass 4 ${lin})
  pontoon_shell_benchmark(shell_mh_cantilever_trapezoidal_shear 0.03
                          DECK cantilever --load shear --skew 45 --pattern trapezoidal ${lin})
  pontoon_shell_benchmark(shell_mh_cantilever_trapezoidal_moment 0.03
                          DECK cantilever --load moment --skew 45 --pattern trapezoidal ${lin})
  pontoon_shell_benchmark(shell_mh_cantilever_parallelogram_shear 0.03 DECK cantilever --load shear --skew 45 ${lin})
  # MacNeal-Harder twisted beam 12 x 2, in-plane load: +0.29 %.
  pontoon_shell_benchmark(shell_mh_twisted_beam_inplane 0.03 DECK twisted-beam --load in-plane ${lin})
  # The same, out-of-plane load on a 24 x 4 mesh: +0.76 % (12 x 2: a known gap below).
  pontoon_shell_benchmark(shell_mh_twisted_beam_outofplane_24x4 0.03 DECK twisted-beam --load out-of-plane --nx 24 --ny 4 ${lin})
  # Scordelis-Lo roof 16 x 16 (quarter): +0.42 %.
  pontoon_shell_benchmark(shell_scordelis_lo_16 0.03 DECK scordelis-lo -n 16 ${lin})
  # Simply supported plate 16 x 16: first frequency from the centre node's zero crossings,
  # measured -0.82 % (48.77 Hz against 49.17), hourglass 0.03 %, 1 and 2 threads bit-identical;
  # uniform pressure, centre deflection +0.12 % against Navier; the same with the nodes offset
  # by +-0.1 t on alternate grid lines (flat elements, 1.8 deg kinks): +0.00 % (+55.1 % before
  # the drilling stiffness, docs/shells.md).
  pontoon_shell_benchmark(shell_plate_frequency_16 0.02 DRIVER --identical DECK plate -n 16)
  pontoon_shell_benchmark(shell_plate_pressure_16 0.01 DECK plate -n 16 --pressure ${lin})
  pontoon_shell_benchmark(shell_plate_pressure_16_kinked 0.02 DECK plate -n 16 --pressure --kink 1e-3 --hold-periods 10 ${lin})
  # Known gaps (measured, BT ELFORM 2, linear load):
  #  twisted beam out-of-plane load, IHQ 1: +3.24 % against 3 % (ramp and hold twice as long:
  #  +3.23 %, so not the transient; 24 x 4: +0.76 %, the test below; drilling factor 0.03:
  #  +6.47 %, docs/shells.md "Drilling rotation").
  pontoon_shell_benchmark(shell_mh_twisted_beam_outofplane 0.03 GAP DECK twisted-beam --load out-of-plane ${lin})
  #  IHQ 4 (stiffness hourglass) with ELFORM 2 on non-parallelogram or warped elements is too
  #  stiff: trapezoidal shear -80.2 % (hourglass 47 % of internal), moment -83.0 % (33 %),
  #  parallelogram shear (trapezoidal end elements) -29.1 % (11 %): the element's one-point
  #  transverse shear is not zero for constant curvature on a trapezoid, and IHQ 1 escapes
  #  through the hourglass modes (shell_bt_plate_model.py gives the same figures; ELFORM 10 with
  #  its edge shear passes); twisted beam in-plane -48.3 % (79 %), out-of-plane -37.9 % (46 %):
  #  a warped element's rotation excites its membrane hourglass rates (ELFORM 10, BWC = 1: the
  #  mean plane; docs/shells.md, "Hourglass control").
  pontoon_shell_benchmark(shell_mh_cantilever_trapezoidal_shear_ihq4 0.03 GAP
                          DECK cantilever --load shear --skew 45 --pattern trapezoidal --hourglass 4 ${lin})
  pontoon_shell_benchmark(shell_mh_cantilever_trapezoidal_moment_ihq4 0.03 GAP
                          DECK cantilever --load moment --skew 45 --pattern trapezoidal --hourglass 4 ${lin})
  pontoon_shell_benchmark(shell_mh_cantilever_parallelogram_shear_ihq4 0.03 GAP
                          DECK cantilever --load shear --skew 45 --hourglass 4 ${lin})
  pontoon_shell_benchmark(shell_mh_twisted_beam_inplane_ihq4 0.03 GAP DECK twisted-beam --load in-plane --hourglass 4 ${lin})
  pontoon_shell_benchmark(shell_mh_twisted_beam_outofplane_ihq4 0.03 GAP DECK twisted-beam --load out-of-plane --hourglass 4 ${lin})
  # IHQ 4 on curved meshes: Scordelis-Lo 16 x 16 +0.00 % (hourglass 0.42 %); pinched hemisphere
  # 16 x 16 quarter -2.79 % and -2.78 % at the two load points (hourglass 0.29 %), 40 s, slow
  # suite (before the Kirchhoff-consistent w hourglass rate: -3.04 % and -6.78 %).
  pontoon_shell_benchmark(shell_scordelis_lo_16_ihq4 0.03 DECK scordelis-lo -n 16 --hourglass 4 ${lin})
  pontoon_shell_benchmark(shell_hemisphere_16_ihq4 0.05 SLOW DECK hemisphere -n 16 --hourglass 4 ${lin})
  # Pinched hemisphere 16 x 16 quarter, IHQ 1 (about 90 s): -2.46 % at both load points
  # (slow suite: -DPONTOON_SLOW_TESTS=ON).
  pontoon_shell_benchmark(shell_hemisphere_16 0.05 SLOW DECK hemisphere -n 16 ${lin})
  # ELFORM 10 (Belytschko-Wong-Chiang: warping correction, edge-sampled transverse shear;
  # docs/shells.md), linear load, measured: twisted beam 12 x 2 in-plane +0.30 %, out-of-plane
  # 24 x 4 +0.71 %; trapezoidal cantilever shear on 12 x 2 and 24 x 4 meshes -0.36 % and
  # -0.22 % (24 x 4: 36 s, slow suite; ELFORM 2 locks there: -86.2 % and -78.6 %),
  # trapezoidal moment 6 x 1 -0.01 %,
  # parallelogram shear +0.72 %; Scordelis-Lo 16 x 16 +0.42 % (flat rectangles: as ELFORM 2).
  set(bwc --elform 10)
  pontoon_shell_benchmark(shell_bwc_twisted_beam_inplane 0.03 DECK twisted-beam --load in-plane ${bwc} ${lin})
  pontoon_shell_benchmark(shell_bwc_twisted_beam_outofplane_24x4 0.03
                          DECK twisted-beam --load out-of-plane --nx 24 --ny 4 ${bwc} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_trapezoidal_shear_12x2 0.03
                          DECK cantilever --load shear --skew 45 --pattern trapezoidal --nx 12 --ny 2 ${bwc} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_trapezoidal_shear_24x4 0.03 SLOW
                          DECK cantilever --load shear --skew 45 --pattern trapezoidal --nx 24 --ny 4 ${bwc} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_trapezoidal_moment 0.03
                          DECK cantilever --load moment --skew 45 --pattern trapezoidal ${bwc} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_parallelogram_shear 0.03 DECK cantilever --load shear --skew 45 ${bwc} ${lin})
  pontoon_shell_benchmark(shell_bwc_scordelis_lo_16 0.03 DECK scordelis-lo -n 16 ${bwc} ${lin})
  # ELFORM 10 with IHQ 4 (stiffness hourglass; its membrane modes on the mean plane): twisted
  # beam in-plane -0.24 % (ELFORM 2: -48.3 %), out-of-plane -1.67 % (-37.9 %), trapezoidal
  # shear -1.49 % (-80.2 %), moment -0.21 % (-83.0 %), parallelogram shear -0.95 % (-29.1 %).
  set(bwc4 --elform 10 --hourglass 4)
  pontoon_shell_benchmark(shell_bwc_twisted_beam_inplane_ihq4 0.03 DECK twisted-beam --load in-plane ${bwc4} ${lin})
  pontoon_shell_benchmark(shell_bwc_twisted_beam_outofplane_ihq4 0.03 DECK twisted-beam --load out-of-plane ${bwc4} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_trapezoidal_moment_ihq4 0.03
                          DECK cantilever --load moment --skew 45 --pattern trapezoidal ${bwc4} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_parallelogram_shear_ihq4 0.03 DECK cantilever --load shear --skew 45 ${bwc4} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_trapezoidal_shear_ihq4 0.03
                          DECK cantilever --load shear --skew 45 --pattern trapezoidal ${bwc4} ${lin})
  # ELFORM 16 (fully integrated, 2 x 2 points, assumed natural strain shear, the membrane's
  # in-plane shear rate as its area mean, drilling free for linear rates; docs/shells.md),
  # measured: cantilever shear -2.00 %, moment -0.87 %, trapezoidal moment -0.83 %, parallelogram
  # shear -2.21 %; twisted beam in-plane -0.47 %, out-of-plane 12 x 2 -0.28 % (the element before
  # 2026-12-25: -8.10 %), 24 x 4 +0.02 %; Scordelis-Lo 16 x 16 -0.43 %; simply supported plate
  # under pressure -0.09 %.
  set(fi --elform 16)
  pontoon_shell_benchmark(shell_fi_cantilever_shear 0.03 DECK cantilever --load shear ${fi} ${lin})
  pontoon_shell_benchmark(shell_fi_cantilever_moment 0.03 DECK cantilever --load moment ${fi} ${lin})
  pontoon_shell_benchmark(shell_fi_cantilever_trapezoidal_moment 0.03
                          DECK cantilever --load moment --skew 45 --pattern trapezoidal ${fi} ${lin})
  pontoon_shell_benchmark(shell_fi_cantilever_parallelogram_shear 0.03 DECK cantilever --load shear --skew 45 ${fi} ${lin})
  pontoon_shell_benchmark(shell_fi_twisted_beam_inplane 0.03 DECK twisted-beam --load in-plane ${fi} ${lin})
  pontoon_shell_benchmark(shell_fi_twisted_beam_outofplane 0.03 DECK twisted-beam --load out-of-plane ${fi} ${lin})
  pontoon_shell_benchmark(shell_fi_twisted_beam_outofplane_24x4 0.03
                          DECK twisted-beam --load out-of-plane --nx 24 --ny 4 ${fi} ${lin})
  pontoon_shell_benchmark(shell_fi_scordelis_lo_16 0.03 DECK scordelis-lo -n 16 ${fi} ${lin})
  pontoon_shell_benchmark(shell_fi_plate_pressure_16 0.01 DECK plate -n 16 --pressure ${fi} ${lin})
  # clamped square plate under pressure, 0.00126532 q a^4 / D: ELFORM 16 -0.10 %, ELFORM 2 +0.31 %
  pontoon_shell_benchmark(shell_fi_plate_pressure_16_clamped 0.01 DECK plate -n 16 --pressure --clamped ${fi} ${lin})
  pontoon_shell_benchmark(shell_plate_pressure_16_clamped 0.01 DECK plate -n 16 --pressure --clamped ${lin})
  # Known gaps: the straight cantilever under in-plane tip shear (one element across; ELFORM 2
  # and 10 held by the drilling term; docs/validation.md): ELFORM 2 -64.9 %, ELFORM 10 -64.9 %,
  # ELFORM 16 -9.6 %. With IHQ 6, QM 1 (the assumed-strain hourglass stiffness), measured:
  # ELFORM 2 and 10 -0.73 %; on the 45 deg meshes -91.3 % (parallelogram) and -92.5 %
  # (trapezoidal), known gaps.
  set(as6 --hourglass 6,1)
  pontoon_shell_benchmark(shell_mh_cantilever_inplane_ihq6 0.03 DRIVER --assumed-strain --identical
                          DECK cantilever --load inplane ${as6} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_inplane_ihq6 0.03 DRIVER --assumed-strain
                          DECK cantilever --load inplane ${bwc} ${as6} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_parallelogram_inplane_ihq6 0.03 GAP DRIVER --assumed-strain
                          DECK cantilever --load inplane --skew 45 ${bwc} ${as6} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_trapezoidal_inplane_ihq6 0.03 GAP DRIVER --assumed-strain
                          DECK cantilever --load inplane --skew 45 --pattern trapezoidal ${bwc} ${as6} ${lin})
  # ELFORM 10 with IHQ 6, QM 1 on the out-of-plane benchmarks, measured: cantilever shear
  # -1.93 %, trapezoidal -2.39 %, parallelogram -1.85 %; twisted beam 12 x 2 in-plane -0.48 %,
  # out-of-plane -1.42 % (IHQ 1: +3.20 %); Scordelis-Lo 16 x 16 -0.25 %.
  pontoon_shell_benchmark(shell_bwc_cantilever_trapezoidal_shear_ihq6 0.03 DRIVER --assumed-strain
                          DECK cantilever --load shear --skew 45 --pattern trapezoidal ${bwc} ${as6} ${lin})
  pontoon_shell_benchmark(shell_bwc_twisted_beam_inplane_ihq6 0.03 DRIVER --assumed-strain
                          DECK twisted-beam --load in-plane ${bwc} ${as6} ${lin})
  pontoon_shell_benchmark(shell_bwc_twisted_beam_outofplane_ihq6 0.03 DRIVER --assumed-strain
                          DECK twisted-beam --load out-of-plane ${bwc} ${as6} ${lin})
  pontoon_shell_benchmark(shell_bwc_scordelis_lo_16_ihq6 0.03 DRIVER --assumed-strain
                          DECK scordelis-lo -n 16 ${bwc} ${as6} ${lin})
  # ELFORM 2 with IHQ 6 (its membrane hourglass rates on the mean plane of a warped element),
  # measured: twisted beam 12 x 2 in-plane -0.49 %, out-of-plane -1.37 % (IHQ 1: +3.24 %); the
  # vibrating plate -0.75 %, its hourglass energy 0.008 % of the internal. The trapezoidal and
  # parallelogram meshes lock under tip shear (-85.3 %, -35.0 %), as with IHQ 4.
  pontoon_shell_benchmark(shell_mh_twisted_beam_inplane_ihq6 0.03 DRIVER --assumed-strain
                          DECK twisted-beam --load in-plane ${as6} ${lin})
  pontoon_shell_benchmark(shell_mh_twisted_beam_outofplane_ihq6 0.03 DRIVER --assumed-strain
                          DECK twisted-beam --load out-of-plane ${as6} ${lin})
  pontoon_shell_benchmark(shell_plate_frequency_16_ihq6 0.02 DRIVER --assumed-strain --identical
                          DECK plate -n 16 ${as6})
  pontoon_shell_benchmark(shell_mh_cantilever_inplane 0.03 GAP DECK cantilever --load inplane ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_inplane 0.03 GAP DECK cantilever --load inplane ${bwc} ${lin})
  pontoon_shell_benchmark(shell_fi_cantilever_inplane 0.03 GAP DECK cantilever --load inplane ${fi} ${lin})
  # Known gap (ELFORM 16, measured): trapezoidal cantilever shear -3.66 % (plate bending; the
  # membrane change above does not move it).
  pontoon_shell_benchmark(shell_fi_cantilever_trapezoidal_shear 0.03 GAP
                          DECK cantilever --load shear --skew 45 --pattern trapezoidal ${fi} ${lin})
  # ELFORM 16 with IHQ 8 (the full projection of warped elements; docs/shells.md), measured:
  # twisted beam in-plane -0.57 %, out-of-plane 12 x 2 -1.65 %, 24 x 4 -0.31 %, Scordelis-Lo
  # 16 x 16 -0.43 %; flat meshes as without it (bit for bit).
  set(fi8 --elform 16 --hourglass 8)
  pontoon_shell_benchmark(shell_fi_ihq8_twisted_beam_inplane 0.03 DECK twisted-beam --load in-plane ${fi8} ${lin})
  pontoon_shell_benchmark(shell_fi_ihq8_twisted_beam_outofplane_24x4 0.03
                          DECK twisted-beam --load out-of-plane --nx 24 --ny 4 ${fi8} ${lin})
  pontoon_shell_benchmark(shell_fi_ihq8_scordelis_lo_16 0.03 DECK scordelis-lo -n 16 ${fi8} ${lin})
  pontoon_shell_benchmark(shell_fi_ihq8_twisted_beam_outofplane 0.03 DECK twisted-beam --load out-of-plane ${fi8} ${lin})
  # Known gaps (ELFORM 10, measured): twisted beam 12 x 2 out-of-plane +3.20 % (ELFORM 2
  # +3.24 %); the 6 x 1 trapezoidal cantilever under tip shear +4.66 % with hourglass energy
  # 12.4 % of the internal (the one element across the width bends through its hourglass modes;
  # +4.74 %, 12.5 % with the Kirchhoff-consistent w hourglass rate); the same with IHQ 4
  # -1.49 % (the test above).
  pontoon_shell_benchmark(shell_bwc_twisted_beam_outofplane 0.03 GAP DECK twisted-beam --load out-of-plane ${bwc} ${lin})
  pontoon_shell_benchmark(shell_bwc_cantilever_trapezoidal_shear 0.03 GAP
                          DECK cantilever --load shear --skew 45 --pattern trapezoidal ${bwc} ${lin})
endif()
