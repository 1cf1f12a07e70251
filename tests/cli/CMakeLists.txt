# Command-line tests of `pontoon` (label cli): exit codes, JSON, dump, format, corpus, docs.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_cli ${CMAKE_CURRENT_SOURCE_DIR})
set(_env "PONTOON_KEYWORDS=${PROJECT_SOURCE_DIR}/keywords")
foreach(case check_good check_bad check_json dump format format_extensions usage ignored run_mach run_loads run_shell_plate run_shell_elform10)
  add_test(NAME cli_${case}
    COMMAND ${Python3_EXECUTABLE} ${_cli}/cli_test.py $<TARGET_FILE:pontoon> ${_cli}/data ${case})
  set_tests_properties(cli_${case} PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${_env}")
endforeach()

# Every file of the public corpus reads and builds without crash or hang (60 s per file).
add_test(NAME cli_corpus
  COMMAND ${Python3_EXECUTABLE} ${_cli}/corpus_test.py $<TARGET_FILE:pontoon> ${PROJECT_SOURCE_DIR}/../shared/corpus)
set_tests_properties(cli_corpus PROPERTIES LABELS cli TIMEOUT 1800 ENVIRONMENT "${_env}")

# docs/keywords.md is generated from keywords/ and must be current.
add_test(NAME cli_keywords_doc
  COMMAND ${Python3_EXECUTABLE} ${_cli}/keywords_doc_test.py $<TARGET_FILE:pontoon> ${PROJECT_SOURCE_DIR}/docs/keywords.md)
set_tests_properties(cli_keywords_doc PROPERTIES LABELS cli ENVIRONMENT "${_env}")

# Every keyword marked support="simulated" has a binder in the model.
add_test(NAME cli_keywords_bound COMMAND $<TARGET_FILE:pontoon> keywords --check-binders)
set_tests_properties(cli_keywords_bound PROPERTIES LABELS cli ENVIRONMENT "${_env}")

# SIGINT during a run: final state written, files readable, binout.h5 complete, non-zero status,
# d3hsp says so (Debian's python3: h5py).
add_test(NAME cli_run_interrupt
  COMMAND /usr/bin/python3 ${_cli}/interrupt_test.py $<TARGET_FILE:pontoon>
          ${PROJECT_SOURCE_DIR}/decks/verification/taylor_bar/taylor_bar.k)
set_tests_properties(cli_run_interrupt PROPERTIES LABELS cli TIMEOUT 180 ENVIRONMENT "${_env}")

# Every keyword marked support="simulated" changes a result: a pair of small decks per keyword
# (tests/cli/simulated_test.py); keywords the engine does nothing with are listed there and fail.
add_test(NAME cli_keywords_simulated
  COMMAND ${Python3_EXECUTABLE} ${_cli}/simulated_test.py $<TARGET_FILE:pontoon>)
set_tests_properties(cli_keywords_simulated PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${_env}")
# Faults during a run: file-size limit (a full disk), read-only folder, a deck of nodes only,
# particles 1e15 m apart: a clear error or a normal end, readable output, no hang.
foreach(case file_size read_only)
  add_test(NAME cli_run_fault_${case}
    COMMAND ${Python3_EXECUTABLE} ${_cli}/run_faults_test.py $<TARGET_FILE:pontoon> ${_cli}/data ${case}
            ${PROJECT_SOURCE_DIR}/decks/verification/taylor_bar/taylor_bar.k)
  set_tests_properties(cli_run_fault_${case} PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${_env}")
endforeach()
foreach(case nodes_only far_apart stray)
  add_test(NAME cli_run_fault_${case}
    COMMAND ${Python3_EXECUTABLE} ${_cli}/run_faults_test.py $<TARGET_FILE:pontoon> ${_cli}/data ${case})
  set_tests_properties(cli_run_fault_${case} PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "${_env}")
endforeach()

# The LS-DYNA d3plot family read back by an independent layout reader, by VTK's vtkLSDynaReader
# and against the VTK series of the same run: solids, SPH 2-D and 3-D, rigid shells, the wedge,
# 8-byte words, a run killed with SIGKILL and one whose write a file-size limit cuts
# (tests/cli/d3plot_test.py).
set(_d3 /usr/bin/python3 ${_cli}/d3plot_test.py $<TARGET_FILE:pontoon>)
set(_vd ${PROJECT_SOURCE_DIR}/decks/verification)
add_test(NAME cli_d3plot_solid COMMAND ${_d3} solid ${_vd}/taylor_bar/taylor_bar.k 2e-5)
add_test(NAME cli_d3plot_words8 COMMAND ${_d3} words8 ${_vd}/taylor_bar/taylor_bar.k 1e-5)
add_test(NAME cli_d3plot_sph2d COMMAND ${_d3} sph ${_vd}/sph_dam_break/dam_break_2d.k 0.01)
add_test(NAME cli_d3plot_sph3d COMMAND ${_d3} sph ${_cli}/data/d3plot_sph3d.k)
add_test(NAME cli_d3plot_rigid_shell COMMAND ${_d3} shells ${_cli}/data/good.k)
add_test(NAME cli_d3plot_wedge COMMAND ${_d3} shells ${_vd}/wedge_short_2d/wedge_short_2d.k 2e-3)
add_test(NAME cli_d3plot_kill COMMAND ${_d3} kill ${_vd}/taylor_bar/taylor_bar.k)
add_test(NAME cli_d3plot_limit COMMAND ${_d3} limit ${_vd}/taylor_bar/taylor_bar.k)
set_tests_properties(cli_d3plot_solid cli_d3plot_words8 cli_d3plot_sph2d cli_d3plot_sph3d cli_d3plot_rigid_shell
                     cli_d3plot_wedge cli_d3plot_kill cli_d3plot_limit PROPERTIES LABELS cli TIMEOUT 600 ENVIRONMENT "${_env}")
# NEIPH / NEIPS history variables: *MAT_003 back stress (solids), *MAT_054 ply failure flags (shells)
add_test(NAME cli_d3plot_history_solid COMMAND ${_d3} history_solid ${_vd}/taylor_bar/taylor_bar.k 2e-5)
add_test(NAME cli_d3plot_history_shell COMMAND ${_d3} history_shell ${PROJECT_SOURCE_DIR}/decks/composite/coupon_0_90s_single.k)
set_tests_properties(cli_d3plot_history_solid cli_d3plot_history_shell PROPERTIES LABELS cli TIMEOUT 600
                     ENVIRONMENT "${_env}")
# Beams: NEL2 connectivity, beam user IDs, the 6 resultants per state (a cantilever and a shell);
# STRFLG solid strains: ln V of a prescribed homogeneous stretch and shear of a cube; MAXINT 4 on
# the 4-ply [0/90]s coupon: every ply point
add_test(NAME cli_d3plot_beams COMMAND ${_d3} beams ${_cli}/data/d3plot_beams.k)
add_test(NAME cli_d3plot_solid_strain COMMAND ${_d3} solid_strain ${_cli}/data/d3plot_solid_strain.k)
add_test(NAME cli_d3plot_maxint COMMAND ${_d3} maxint ${PROJECT_SOURCE_DIR}/decks/composite/coupon_0_90s_single.k)
set_tests_properties(cli_d3plot_beams cli_d3plot_solid_strain cli_d3plot_maxint PROPERTIES LABELS cli TIMEOUT 600 ENVIRONMENT "${_env}")
# The rest of decks/verification through the same checks (each runs in seconds): one-element EOS
# and patch decks and the elastic bar as solids, the rigid-body decks, still water as SPH.
foreach(spec
    "solid|elastic_bar/elastic_bar.k" "solid|eos_gruneisen_hertel/eos_gruneisen_hertel.k"
    "solid|eos_gruneisen_kuroda/eos_gruneisen_kuroda.k" "solid|eos_gruneisen_liu/eos_gruneisen_liu.k"
    "solid|eos_gruneisen_tabiei/eos_gruneisen_tabiei.k" "solid|eos_gruneisen_webster/eos_gruneisen_webster.k"
    "solid|eos_linear_polynomial/eos_linear_polynomial.k" "solid|patch_bilinear_plasticity/patch_bilinear_plasticity.k"
    "solid|patch_simple_shear/patch_simple_shear.k" "solid|patch_uniaxial_strain/patch_uniaxial_strain.k"
    "rigid|rigid_cmo/rigid_cmo.k" "rigid|rigid_throw/rigid_throw.k" "sph|sph_still_water/still_water_2d.k")
  string(REPLACE "|" ";" _f "${spec}")
  list(GET _f 0 _mode)
  list(GET _f 1 _deck)
  get_filename_component(_name ${_deck} NAME_WE)
  add_test(NAME cli_d3plot_verify_${_name} COMMAND ${_d3} ${_mode} ${_vd}/${_deck})
  set_tests_properties(cli_d3plot_verify_${_name} PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${_env}")
endforeach()

# The thesis [0/90]s coupon (decks/composite/) against tools/clt: modulus, matrix-cracking knee,
# fibre failure (strip), energy balance (docs/validation.md, "Shells and composites").
foreach(case single strip)
  add_test(NAME cli_composite_coupon_${case}
    COMMAND ${Python3_EXECUTABLE} ${_cli}/shell_composite_test.py $<TARGET_FILE:pontoon> ${PROJECT_SOURCE_DIR} ${case})
  set_tests_properties(cli_composite_coupon_${case} PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "${_env}")
endforeach()

# *MAT_054 residual stress limits SLIMT1, SLIMC1, SLIMS on one shell (elout): the stress held at
# 0.5 x strength past the failure, 0 without; 1 and 2 threads and the scalar path the same bits.
foreach(case tension compression shear)
  add_test(NAME cli_composite_slim_${case}
    COMMAND /usr/bin/python3 ${_cli}/shell_composite_slim_test.py $<TARGET_FILE:pontoon> ${case})
  set_tests_properties(cli_composite_slim_${case} PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "${_env}")
endforeach()
# *MAT_054 transverse shear damage EPSF/EPSR/TSMD on a thick shell sheared through its thickness.
foreach(case damage erode)
  add_test(NAME cli_composite_shear_damage_${case}
    COMMAND /usr/bin/python3 ${_cli}/shell_composite_shear_damage_test.py $<TARGET_FILE:pontoon> ${case})
  set_tests_properties(cli_composite_shear_damage_${case} PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "${_env}")
endforeach()
# *MAT_054 PFL: the crashfront starts once PFL percent of an element's layers failed.
add_test(NAME cli_composite_pfl
  COMMAND /usr/bin/python3 ${_cli}/shell_composite_pfl_test.py $<TARGET_FILE:pontoon>)
set_tests_properties(cli_composite_pfl PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "${_env}")

# The shell batch kernel against the scalar path (PONTOON_SHELL_SCALAR=1) on whole runs, 1 and 2
# threads, every output file the same bits: the coupons and a generated 2,560-shell plate of
# *MAT_054, *MAT_055 and angled *MAT_ELASTIC plies through layer failure and deletion.
foreach(case coupon_single coupon_strip plate)
  add_test(NAME cli_shell_batch_${case}
    COMMAND /usr/bin/python3 ${_cli}/shell_batch_test.py $<TARGET_FILE:pontoon> ${PROJECT_SOURCE_DIR} ${case})
  set_tests_properties(cli_shell_batch_${case} PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${_env}")
endforeach()

# Laminate strips of *MAT_054 plies (tools/shell_deck laminate-strip) against tools/clt, within 2 %:
# Ex, Ey, Gxy and the flexural compliance d11 from a cantilever and from a free strip under end
# moments (the moment drive also checks d12 and d16; plies split in 8 layers of the same angle:
# one point per layer; docs/shells.md). NAME|LAYUP|DRIVE|SPLIT.
foreach(spec qi_ex|0/45/-45/90s|tension|1 qi_ey|0/45/-45/90s|tension-y|1 qi_gxy|0/45/-45/90s|shear|1
        qi_d11|0/45/-45/90s|cantilever|8 pm30_ex|30/-30s|tension|1 pm30_ey|30/-30s|tension-y|1
        pm30_gxy|30/-30s|shear|1 pm30_d11|30/-30s|cantilever|8 cp_gxy|0/90|shear|1 cp_d11|0/90|cantilever|8
        qi_d11_free|0/45/-45/90s|moment|8 pm30_d11_free|30/-30s|moment|8 cp_d11_free|0/90|moment|8
        cp_ex_free|0/90|tension-free|8 cp_ey_free|0/90|tension-y-free|8)
  string(REPLACE "|" ";" _f "${spec}")
  list(GET _f 0 _name)
  list(GET _f 1 _layup)
  list(GET _f 2 _drive)
  list(GET _f 3 _split)
  add_test(NAME cli_laminate_${_name}
    COMMAND /usr/bin/python3 ${_cli}/shell_laminate_test.py $<TARGET_FILE:pontoon> ${PROJECT_SOURCE_DIR}
            ${_layup} ${_drive} 0.02 ${_split})
  set_tests_properties(cli_laminate_${_name} PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "${_env}")
endforeach()
# Known gap: the [+-30]s cantilever's d11 is -3.05 % of CLT's free-strip d11, the same for every
# drilling factor from 0.1 to 0.003 (0, a mechanism: -1.47 %); the clamped root holds the twist
# (L / b = 10: -1.41 %; 20 x 4 mesh -13.9 %, 40 x 4 on L / b = 10 -7.5 %: an end effect the
# finer mesh resolves; docs/shells.md, "Drilling rotation"). The same strip free under end
# moments (pm30_d11_free) gives CLT's d11 within 0.2 %: the gap is the reference, not the element.
set_tests_properties(cli_laminate_pm30_d11 PROPERTIES LABELS "cli;known_gap" DISABLED TRUE)

# SPH water against a deformable *PART_COMPOSITE shell panel: no particle through the panel,
# energy balance, 1 and 2 threads bit-identical (tests/cli/shell_sph_panel_test.py).
foreach(case pushed free)
  add_test(NAME cli_shell_sph_panel_${case}
    COMMAND /usr/bin/python3 ${_cli}/shell_sph_panel_test.py $<TARGET_FILE:pontoon> ${case})
  set_tests_properties(cli_shell_sph_panel_${case} PROPERTIES LABELS cli TIMEOUT 600 ENVIRONMENT "${_env}")
endforeach()

# A free-falling deformable shell wedge against the rigid wedge of the same mass
# (tests/cli/wedge_deformable_test.py, tools/wedge_deck --deformable-shell).
add_test(NAME cli_wedge_deformable
  COMMAND /usr/bin/python3 ${_cli}/wedge_deformable_test.py $<TARGET_FILE:pontoon> ${PROJECT_SOURCE_DIR}/tools/wedge_deck)
set_tests_properties(cli_wedge_deformable PROPERTIES LABELS cli TIMEOUT 900 ENVIRONMENT "${_env}")

# Lumped masses, *PART_INERTIA and *RIGIDWALL_PLANAR against closed-form results (mass_wall_test.py).
foreach(case falling_mass mass_frequency mass_part part_inertia wall_rigid wall_friction wall_solid)
  add_test(NAME cli_mass_wall_${case}
    COMMAND ${Python3_EXECUTABLE} ${_cli}/mass_wall_test.py $<TARGET_FILE:pontoon> ${case})
  set_tests_properties(cli_mass_wall_${case} PROPERTIES LABELS cli TIMEOUT 240 ENVIRONMENT "${_env}")
endforeach()

# Shell time histories: elout of *DATABASE_HISTORY_SHELL (uniaxial stress, a rotated element,
# a cantilever's surface strains, binout.h5 against elout) and the shells' glstat/matsum
# energies (tests/cli/shell_elout_test.py).
foreach(case tension rotated bending binout energy offset)
  add_test(NAME cli_shell_elout_${case}
    COMMAND /usr/bin/python3 ${_cli}/shell_elout_test.py $<TARGET_FILE:pontoon> ${case})
  set_tests_properties(cli_shell_elout_${case} PROPERTIES LABELS cli TIMEOUT 240 ENVIRONMENT "${_env}")
endforeach()

# Shell-to-shell contact (*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE / _SINGLE_SURFACE): two plates
# meeting at speed, Coulomb sliding, a hairpin folding onto itself (tests/cli/shell_contact_test.py);
# tube_threads: a 10 x 40 shell square tube crushed 25 mm, 1 and 2 threads identical; the
# decks/shells/tube_al_50x1.5.k crush against the folding theory is slow (docs/validation.md).
foreach(case plates friction fold tube_threads)
  add_test(NAME cli_shell_contact_${case}
    COMMAND /usr/bin/python3 ${_cli}/shell_contact_test.py $<TARGET_FILE:pontoon> ${case})
  set_tests_properties(cli_shell_contact_${case} PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${_env}")
endforeach()
if(PONTOON_SLOW_TESTS)
  add_test(NAME slow.shell_contact_tube
    COMMAND /usr/bin/python3 ${_cli}/shell_contact_test.py $<TARGET_FILE:pontoon> tube)
  set_tests_properties(slow.shell_contact_tube PROPERTIES LABELS slow TIMEOUT 3600 ENVIRONMENT "${_env}")
  # the same tube with perfectly plastic curves (108 and 180 MPa): energy kept by the shell contact
  add_test(NAME slow.shell_contact_tube_plastic
    COMMAND /usr/bin/python3 ${_cli}/shell_contact_test.py $<TARGET_FILE:pontoon> tube_plastic)
  set_tests_properties(slow.shell_contact_tube_plastic PROPERTIES LABELS slow TIMEOUT 3600 ENVIRONMENT "${_env}")
endif()
# Aircraft-study output: rwforc against the wall impulse and stonewall energy, accelerometers
# against rigid-body kinematics (aircraft_test.py).
foreach(case rwforc_solid rwforc_rigid accelerometer spotweld tied_solid tied_shell_edge tied_shell_edge_bending bad_input
    nodal_rigid_spc spotweld_ep spotweld_swforc)
  add_test(NAME cli_aircraft_${case}
    COMMAND /usr/bin/python3 ${_cli}/aircraft_test.py $<TARGET_FILE:pontoon> ${case})
  set_tests_properties(cli_aircraft_${case} PROPERTIES LABELS cli TIMEOUT 240 ENVIRONMENT "${_env}")
endforeach()
# Tied contacts on a rigid surface: the tied nodes are extra nodes of the body (tied_rigid_test.py).
add_test(NAME cli_tied_rigid
  COMMAND /usr/bin/python3 ${_cli}/tied_rigid_test.py $<TARGET_FILE:pontoon> ${_cli}/data/tied_rigid_edge.k)
set_tests_properties(cli_tied_rigid PROPERTIES LABELS cli TIMEOUT 240 ENVIRONMENT "${_env}")
# `pontoon check` names every refusal `pontoon run` makes at set-up (check_refusals_test.py).
add_test(NAME cli_check_refusals COMMAND /usr/bin/python3 ${_cli}/check_refusals_test.py $<TARGET_FILE:pontoon>)
set_tests_properties(cli_check_refusals PROPERTIES LABELS cli TIMEOUT 240 ENVIRONMENT "${_env}")
# Restart dumps (tests/cli/restart_test.py): a run stopped at a dump (D3DUMP cycles, the d3kil
# sense switch sw1, SIGTERM) and continued equals the run that never stopped, bit for bit, on 1
# and 2 threads; foreign and damaged dumps are refused; a restart deck extends ENDTIM.
set(_decks ${PROJECT_SOURCE_DIR}/decks)
foreach(spec
    "solid_cycles|verification/taylor_bar/taylor_bar.k|cycles|1e-5|150"
    "solid_sw1|verification/taylor_bar/taylor_bar.k|sw1|3e-5"
    "solid_sigterm|verification/taylor_bar/taylor_bar.k|sigterm|2e-5"
    "solid_switches|verification/taylor_bar/taylor_bar.k|switches|4e-5"
    "solid_extend|verification/taylor_bar/taylor_bar.k|extend|1e-5"
    "refuse|verification/taylor_bar/taylor_bar.k|refuse|2e-6"
    "shell_cycles|shells/plate_pressure_16.k|cycles|0.02|700"
    "shell_sigterm|shells/plate_pressure_16.k|sigterm|0.1"
    "rigid_cycles|verification/rigid_cmo/rigid_cmo.k|cycles|0.2|300"
    "prescribed_cycles|verification/patch_simple_shear/patch_simple_shear.k|cycles|0.1|200"
    "sph_cycles|verification/sph_dam_break/dam_break_2d.k|cycles|0.004|25"
    "wedge_cycles|verification/wedge_short_2d/wedge_short_2d.k|cycles|8e-5|25"
    "sph_coupling_cycles|simulated:*DEFINE_SPH_TO_SPH_COUPLING|cycles|0.001|60"
    "hybrid_cycles|simulated:*DEFINE_ADAPTIVE_SOLID_TO_SPH|cycles|0.05|6"
    "surface_contact_cycles|simulated:*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE|cycles|0.1|250"
    "single_surface_cycles|simulated:*CONTACT_AUTOMATIC_SINGLE_SURFACE|cycles|0.1|250"
    "tied_cycles|simulated:*CONTACT_TIED_NODES_TO_SURFACE|cycles|0.05|10"
    "spotweld_cycles|simulated:*CONSTRAINED_SPOTWELD|cycles|0.05|5"
    "accelerometer_cycles|simulated:*ELEMENT_SEATBELT_ACCELEROMETER|cycles|0.05|5"
    "beam_cycles|simulated:*SECTION_BEAM|cycles|0.05|5"
    "tied_rigid_cycles|../tests/cli/data/tied_rigid_edge.k|cycles|0.1|60"
    "tied_rigid_hinge_cycles|../tests/cli/data/tied_rigid_nodes.k|cycles|0.1|60"
    "sph_multirate_cycles|../tests/cli/data/wedge_multirate_2d.k|cycles|0.003|27"
    "swforc_cycles|simulated:*DATABASE_SWFORC|cycles|0.05|5"
    "spotweld_ep_cycles|../tests/cli/data/spotweld_ep_strips.k|cycles|3e-4|100"
    "rwforc_cycles|simulated:*DATABASE_RWFORC|cycles|0.05|5"
    "mat054_pfl_cycles|../tests/cli/data/mat054_pfl_strip.k|cycles|1e-3|712"
    "mat054_shear_damage_cycles|../tests/cli/data/mat054_shear_damage.k|cycles|1e-3|300")
  string(REPLACE "|" ";" _f "${spec}")
  list(GET _f 0 _name)
  list(GET _f 1 _deck)
  list(SUBLIST _f 2 -1 _args)
  if(NOT _deck MATCHES "^simulated:")
    set(_deck ${_decks}/${_deck})
  endif()
  add_test(NAME cli_restart_${_name}
    COMMAND /usr/bin/python3 ${_cli}/restart_test.py $<TARGET_FILE:pontoon> ${_deck} ${_args})
  set_tests_properties(cli_restart_${_name} PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${_env}")
endforeach()
# *TERMINATION_NODE / _BODY stop within one cycle's motion past the bound; restart decks with
# *CHANGE_ cards, termination cards and output intervals; refusals; the D3DUMP layout
# (tests/cli/termination_test.py).
foreach(mode node body changes refuse d3dump)
  add_test(NAME cli_termination_${mode}
    COMMAND /usr/bin/python3 ${_cli}/termination_test.py $<TARGET_FILE:pontoon> ${mode})
  set_tests_properties(cli_termination_${mode} PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "${_env}")
endforeach()
# Beams through the command line (tests/cli/beam_test.py, docs/beams.md): bad input and the
# statics of a cantilever in the VTK series and glstat.
foreach(case bad_input cantilever)
  add_test(NAME cli_beam_${case}
    COMMAND /usr/bin/python3 ${_cli}/beam_test.py $<TARGET_FILE:pontoon> ${case})
  set_tests_properties(cli_beam_${case} PROPERTIES LABELS cli TIMEOUT 240 ENVIRONMENT "${_env}")
endforeach()

# The end-of-run energy warning: the stress sweep's harshest wedge corner (ratio 0.64) ends with
# it in the terminal and d3hsp, its base case (ratio 0.999) without it (tests/cli/energy_warning_test.py).
add_test(NAME cli_energy_warning
         COMMAND /usr/bin/python3 ${_cli}/energy_warning_test.py $<TARGET_FILE:pontoon> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_energy_warning PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# Buoyancy of a fixed rigid square in still SPH water: with the contact surface on the body the
# water's edge meets it (within 6 % of rho g V), with it half a spacing inside the water sees a
# thinner body (tests/cli/sph_buoyancy_test.py, docs/contact.md "Contact thickness").
add_test(NAME cli_contact_sph_buoyancy
         COMMAND /usr/bin/python3 ${_cli}/sph_buoyancy_test.py $<TARGET_FILE:pontoon>)
set_tests_properties(cli_contact_sph_buoyancy PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# Still water from zero pressure with gravity ramped over 5 acoustic periods and density
# diffusion: floor pressure within 2 % of rho g H over the last 5 of 20 periods, KE / PE < 1e-4
# (measured FORM 1: 2-D +0.53 % at the end, 0.74 % largest, KE/PE 1.5e-7; 3-D +1.29 %, 1.76 %,
# 6.1e-7; FORM 0 2-D +1.61 %, 1.84 %); the step start still rings (2-D FORM 1: 46.8 %), the
# known gap of docs/sph.md "Starting still water" (tests/cli/sph_settle_test.py).
# The consistent hydrostatic start (IHYDRO 2, gravity from t = 0): floor pressure within 1 % of
# rho g H and of the weight per area at every sample of the 20 periods (measured FORM 1: 2-D
# 0.51 % / 0.57 %, 3-D 0.52 % / 0.60 %); IHYDRO 1 overshoots by more than 1 % (2-D FORM 1: 2.24 %).
foreach(_case "ramp_2d;2;1;ramp" "ramp_3d;3;1;ramp" "ramp_2d_form0;2;0;ramp" "step_2d;2;1;step"
              "hydro_2d;2;1;hydro2" "hydro_3d;3;1;hydro2" "hydro1_2d;2;1;hydro1")
  list(GET _case 0 _n)
  list(GET _case 1 _d)
  list(GET _case 2 _f)
  list(GET _case 3 _s)
  add_test(NAME cli_sph_settle_${_n}
           COMMAND /usr/bin/python3 ${_cli}/sph_settle_test.py $<TARGET_FILE:pontoon> ${_d} ${_f} ${_s})
  set_tests_properties(cli_sph_settle_${_n} PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endforeach()
