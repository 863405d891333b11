# Exact restart (label `restart`, names restart_*): check_restart.py runs a case uninterrupted,
# runs it again and stops it midway -- SIGKILL (nothing written at the kill: the restart starts
# from the last checkpoint in place) or SIGTERM (the run checkpoints at the end of its step and
# exits 143) -- continues it with --restart, and requires every probe file, snapshot dataset and
# later checkpoint (all fields, all model state) to equal the uninterrupted run's bit for bit.
# One case per kind of state: coupled fluid + TLSPH, a re-sorting fluid, TLSPH fracture, pinball
# contact, a classic UL solid with stress points. The sanitizer pass runs the SIGTERM gate and the
# UL plate (label slow marks the others Release-only).
#
# fsi_add_restart_test(NAME DECK cases/x/x.yml MODE kill|term EVERY K [STOP_AT N] [NP n]
#                      [RESTART_NP m] [SET k=v ...] [LABELS ...])
# RESTART_NP: continue on m ranks (another decomposition): probes within 1e-7 of their range, the
# rank-invariance tolerance (tests/mpi/CMakeLists.txt), instead of bit for bit.
function(fsi_add_restart_test name)
  cmake_parse_arguments(R "" "DECK;MODE;EVERY;STOP_AT;NP;RESTART_NP" "SET;LABELS" ${ARGN})
  set(args --mode ${R_MODE} --every ${R_EVERY} --mpirun ${MPIEXEC_EXECUTABLE})
  if(R_NP)
    list(APPEND args --np ${R_NP})
  endif()
  if(R_RESTART_NP)
    list(APPEND args --restart-np ${R_RESTART_NP})
  endif()
  if(R_STOP_AT)
    list(APPEND args --stop-at ${R_STOP_AT})
  endif()
  foreach(s ${R_SET})
    list(APPEND args --set ${s})
  endforeach()
  add_test(NAME ${name}
           COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:sphfsi>
                   ${CMAKE_BINARY_DIR}/tests/restart/${name} ${PROJECT_SOURCE_DIR}/${R_DECK} ${args})
  set(env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1")
  if(FSI_SANITIZE) # MPI's own allocations, suppressed by library name (tests/lsan.supp)
    list(APPEND env
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:fast_unwind_on_malloc=0"
      "OMPI_MCA_mca_base_component_disable_dlclose=1")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "restart;${R_LABELS}" TIMEOUT 600
                       ENVIRONMENT "${env}")
  if(R_NP OR R_RESTART_NP)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE) # its ranks take both cores
  endif()
  # the run manifest (tests/CMakeLists.txt): the uninterrupted run, on one rank
  fsi_manifest_add(${name} restart ${R_DECK} SET ${R_SET})
endfunction()

set(_gate bodies.0.spacing=0.0025 bodies.1.spacing=0.0025
    "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]" "bodies.1.geometry.0.box.max=[0.5075,0.2]"
    solver.end_time=0.03 output.snapshot_interval=0.005 output.probe_interval=0.0005)
# the sampled probes (their peaks and impulses, accumulated over every step, are in the
# checkpoint): sensors on the left wall and on the floor under the column, the force on the left
# wall's column and on the tank (the gate's mirrors left out)
set(_gate_probes
    "probes.4={name: s_wall, type: sensor, body: water, point: [0, 0.05], normal: [1, 0]}"
    "probes.5={name: s_floor, type: sensor, body: water, point: [0.05, 0], normal: [0, 1], size: 0.01}"
    "probes.6={name: f_wall, type: force, body: tank, region: {min: [-1, -1], max: [0, 1]}, about: [0, 0]}"
    "probes.7={name: f_tank, type: force, body: tank}")
fsi_add_restart_test(restart_gate_kill DECK cases/elastic_gate/elastic_gate.yml MODE kill
  EVERY 100 SET ${_gate} ${_gate_probes} LABELS slow)
fsi_add_restart_test(restart_gate_term DECK cases/elastic_gate/elastic_gate.yml MODE term
  EVERY 100 SET ${_gate} ${_gate_probes})
fsi_add_restart_test(restart_dam_break_kill DECK cases/dam_break_2d/dam_break_2d.yml MODE kill
  EVERY 200 SET bodies.0.spacing=0.05 bodies.1.spacing=0.05 bodies.0.material.sound_speed=44.3
  "bodies.1.geometry.0.box.min=[-0.15,-0.15]" "bodies.1.geometry.0.box.max=[4.15,3.0]"
  output.snapshot_interval=0.25 solver.end_time=1.0 LABELS slow)
# killed after most bonds broke (453 by step ~800)
fsi_add_restart_test(restart_notched_strip_kill DECK cases/notched_strip/notched_strip.yml
  MODE kill EVERY 300 STOP_AT 900 SET output.snapshot_interval=0.0005 LABELS slow)
# quadratic weights after fracture: the fits of the damaged particles are redone from the restored
# bonds (fsi_tlsph_restored), on one rank and on two. The strip shatters with quadratic weights
# (17,801 bond ends by 5e-4 s, cases/README.md); the checkpoint of step 40,000 (t ~ 5.1e-4 s) falls
# where bonds break only now and then, so the steps after the restart use the restored fits; each
# test fails without the refit
fsi_add_restart_test(restart_notched_strip_quadratic_kill DECK cases/notched_strip/notched_strip.yml
  MODE kill EVERY 5000 STOP_AT 41000 SET output.snapshot_interval=0 bodies.0.gradient=quadratic
  solver.end_time=5.6e-4 LABELS slow)
fsi_add_restart_test(restart_notched_strip_quadratic_np2_kill DECK cases/notched_strip/notched_strip.yml
  MODE kill EVERY 5000 STOP_AT 41000 NP 2 SET output.snapshot_interval=0
  bodies.0.gradient=quadratic solver.end_time=5.6e-4 LABELS "mpi;slow")
fsi_add_restart_test(restart_rings_kill DECK cases/contact/rings.yml MODE kill EVERY 400
  STOP_AT 1600 LABELS slow)
# TLSPH with stress points (first-order weights, one rank and two): the points' F, P and history
# are model state (tlsph:sp_*, each rank's own points) and must come back bit for bit.
fsi_add_restart_test(restart_plate_tlsph_sp_kill DECK cases/plate_periods/plate_10_030.yml MODE kill
  EVERY 500 STOP_AT 1000 SET solver.end_time=0.05 bodies.0.gradient=linear
  bodies.0.stress_points=true LABELS slow)
fsi_add_restart_test(restart_plate_tlsph_sp_np2_kill DECK cases/plate_periods/plate_10_030.yml
  MODE kill EVERY 500 STOP_AT 1000 NP 2 SET solver.end_time=0.05 bodies.0.gradient=linear
  bodies.0.stress_points=true LABELS slow)
fsi_add_restart_test(restart_plate_ul_kill DECK cases/seed_study/plate_ul.yml MODE kill EVERY 100
  SET solver.end_time=0.02 bodies.0.stabilisation.type=stress_points
  output.snapshot_interval=0.004)
# the same on 2 ranks (a decomposed TLSPH body: owned rows and per-rank state; SIGKILL of every
# rank at once; SIGTERM forwarded by mpirun)
fsi_add_restart_test(restart_notched_strip_np2_kill DECK cases/notched_strip/notched_strip.yml
  MODE kill EVERY 300 STOP_AT 900 NP 2 SET output.snapshot_interval=0.0005 LABELS "mpi;slow")
fsi_add_restart_test(restart_notched_strip_np2_term DECK cases/notched_strip/notched_strip.yml
  MODE term EVERY 300 STOP_AT 900 NP 2 SET output.snapshot_interval=0.0005 LABELS "mpi;slow")
# restart on another rank count (fracture: broken bonds matched by their end gids, failed flags
# and corrections moved with their particles, counters re-summed): 2 ranks continued on 1, and 1
# continued on 4, against the uninterrupted run within the rank-invariance tolerance
fsi_add_restart_test(restart_notched_strip_np2_to_np1 DECK cases/notched_strip/notched_strip.yml
  MODE kill EVERY 300 STOP_AT 900 NP 2 RESTART_NP 1
  SET solver.end_time=1.5e-3 output.snapshot_interval=0 LABELS "mpi;slow")
fsi_add_restart_test(restart_notched_strip_np1_to_np4 DECK cases/notched_strip/notched_strip.yml
  MODE term EVERY 300 STOP_AT 900 RESTART_NP 4
  SET solver.end_time=1.5e-3 output.snapshot_interval=0 LABELS "mpi;slow")
# the same for pinball contact against a plane (planes' positions, contact work re-summed)
fsi_add_restart_test(restart_contact_bar_wall_np2_to_np1 DECK cases/contact/bar_wall.yml
  MODE kill EVERY 200 STOP_AT 400 NP 2 RESTART_NP 1
  SET contact.self_contact=false output.snapshot_interval=0 LABELS "mpi;slow")
# fracture with self-contact on another rank count: the pinball lists are rebuilt from the
# restored bonds (the symmetric deck with a 2 m/s drift, as mpi_contact_fragments)
fsi_add_restart_test(restart_contact_fragments_np2_to_np1 DECK cases/contact/fragments.yml
  MODE kill EVERY 1000 STOP_AT 2000 NP 2 RESTART_NP 1
  SET "bodies.0.initial.velocity=[\"10 * (2 * step(x - 0.1) - 1) + 2\", \"0\"]"
      solver.end_time=1.5e-3 output.snapshot_interval=0 LABELS "mpi;slow")
# a decomposed fluid (particles migrate, regions recut, ghosts rebuilt with the lists): on 2 ranks
# bit for bit after SIGKILL (the owned rows as written, the regions and the build positions
# restored, the ghosts chosen again where the last list build chose them) and after SIGTERM;
# on another rank count (an even share of the rows, regions cut afresh, new lists) within the
# rank-invariance tolerance: 2 -> 1 and 1 -> 4 ranks
set(_dam bodies.0.spacing=0.05 bodies.1.spacing=0.05 bodies.0.material.sound_speed=44.3
    "bodies.1.geometry.0.box.min=[-0.15,-0.15]" "bodies.1.geometry.0.box.max=[4.15,3.0]"
    solver.end_time=1.0)
fsi_add_restart_test(restart_dam_break_np2_kill DECK cases/dam_break_2d/dam_break_2d.yml MODE kill
  EVERY 200 NP 2 SET ${_dam} output.snapshot_interval=0.25 LABELS "mpi;slow")
# (mpirun forwards SIGTERM to its ranks about a second late: the run goes on to 3 s, 9,000
# steps, so that the signal arrives well before its end)
fsi_add_restart_test(restart_dam_break_np2_term DECK cases/dam_break_2d/dam_break_2d.yml MODE term
  EVERY 200 STOP_AT 700 NP 2 SET ${_dam} solver.end_time=3.0 output.snapshot_interval=0.5
  LABELS "mpi;slow")
fsi_add_restart_test(restart_dam_break_np2_to_np1 DECK cases/dam_break_2d/dam_break_2d.yml
  MODE kill EVERY 200 NP 2 RESTART_NP 1 SET ${_dam} output.snapshot_interval=0 LABELS "mpi;slow")
fsi_add_restart_test(restart_dam_break_np1_to_np4 DECK cases/dam_break_2d/dam_break_2d.yml
  MODE term EVERY 200 STOP_AT 700 RESTART_NP 4 SET ${_dam} output.snapshot_interval=0
  LABELS "mpi;slow")
# the coupled gate on 2 ranks (mirrors moving with the fluid's walls, the plans rebuilt after the
# restart): bit for bit after SIGKILL; continued on 1 rank (the coupling's per-particle state
# follows the gate's particles by gid; the wall set back in the deck's gid order) within the
# rank-invariance tolerance
fsi_add_restart_test(restart_gate_np2_kill DECK cases/elastic_gate/elastic_gate.yml MODE kill
  EVERY 100 NP 2 SET ${_gate} ${_gate_probes} LABELS "mpi;slow")
fsi_add_restart_test(restart_gate_np2_to_np1 DECK cases/elastic_gate/elastic_gate.yml MODE kill
  EVERY 100 NP 2 RESTART_NP 1 SET ${_gate} ${_gate_probes} LABELS "mpi;slow")
# the gate with the pinball coupling (pinballs of 0.5 dp: the multipliers hold fluid particles
# from 0.009 s on; the layer's lists and work in the checkpoint): bit for bit after SIGKILL on 1
# and 2 ranks, and continued on 1 rank within the rank-invariance tolerance (to 0.0115 s: the
# impulses amplify the ranks' round-off, tests/mpi/CMakeLists.txt)
set(_gate_pinball coupling.method=pinball coupling.radius_factor=0.5)
fsi_add_restart_test(restart_gate_pinball_kill DECK cases/elastic_gate/elastic_gate.yml MODE kill
  EVERY 100 SET ${_gate} ${_gate_pinball} LABELS slow)
fsi_add_restart_test(restart_gate_pinball_np2_kill DECK cases/elastic_gate/elastic_gate.yml
  MODE kill EVERY 100 NP 2 SET ${_gate} ${_gate_pinball} LABELS "mpi;slow")
fsi_add_restart_test(restart_gate_pinball_np2_to_np1 DECK cases/elastic_gate/elastic_gate.yml
  MODE kill EVERY 100 NP 2 RESTART_NP 1 SET ${_gate} ${_gate_pinball} solver.end_time=0.0115
  LABELS "mpi;slow")
# a classic UL solid split over 2 ranks (ghosts chosen at every search): bit for bit, and
# continued on 1 rank within the rank-invariance tolerance
fsi_add_restart_test(restart_plate_ul_np2_kill DECK cases/seed_study/plate_ul.yml MODE kill
  EVERY 100 NP 2 SET solver.end_time=0.02 bodies.0.stabilisation.type=conservative_smoothing
  output.snapshot_interval=0.004 LABELS "mpi;slow")
fsi_add_restart_test(restart_plate_ul_np2_to_np1 DECK cases/seed_study/plate_ul.yml MODE kill
  EVERY 100 NP 2 RESTART_NP 1 SET solver.end_time=0.02
  bodies.0.stabilisation.type=conservative_smoothing output.snapshot_interval=0 LABELS "mpi;slow")

# Tiers (tests/cases/CMakeLists.txt): label `long` (--full only) for the rings' kill-restart
# (54 s; the notched strip's and the gate's kill-restarts stand for it in the CI tier), the
# notched strip's one-rank kill, SIGTERM on 2 ranks and 1 -> 4 ranks (its 2-rank kill and
# 2 -> 1 stand for them), the dam break's SIGTERM on 2 ranks (its 2-rank kill); the SIGTERM
# gate runs under the sanitizers.
set_property(TEST restart_rings_kill restart_notched_strip_kill restart_notched_strip_np2_term
             restart_notched_strip_np1_to_np4 restart_dam_break_np2_term
             APPEND PROPERTY LABELS long)
set_property(TEST restart_gate_term APPEND PROPERTY LABELS asan)

fsi_manifest_flush() # the run manifest's lines of these tests, with their labels as set above
# The gate in finite-element beams (nodes with rotations, the skin of wall particles): killed and
# continued to the same bits.
fsi_add_restart_test(restart_gate_fe_kill DECK cases/elastic_gate/elastic_gate_fe_beam.yml MODE kill
  EVERY 100 SET ${_gate} LABELS "fe")
