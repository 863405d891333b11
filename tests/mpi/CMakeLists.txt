# Rank invariance (label `mpi`, names mpi_*): check_ranks.py runs a case on 1, 2 and 4 ranks
# (mpirun --oversubscribe) and compares every probe column with the one-rank run, broken-bond
# counts exactly. Decomposed runs add the same terms in another order (each rank's bonds follow
# its own cell grid; probes sum the ranks' shares), so they differ by round-off amplified over
# the steps: measured worst 3.2e-9 of the probe's range (plastic bar to 2.4 ms, 7411 steps;
# oscillating plate 1.5e-9 over 138525 steps), hence the tolerance 1e-7. The runs here are
# shortened (still past yield and past the fracture) to keep CI time; each runs alone
# (RUN_SERIAL) so that its 4 ranks share the 2 cores with nothing else. Decomposed so far: TLSPH solids with
# leapfrog (with stress points too), and pinball contact of one body against rigid planes (fluids,
# contact between bodies, coupling; docs/parallel.md).
function(fsi_add_mpi_test name)
  cmake_parse_arguments(M "" "DECK;TOL" "SET;LABELS" ${ARGN})
  if(NOT M_TOL)
    set(M_TOL 1e-7)
  endif()
  set(args --ranks 2 4 --tol ${M_TOL} --mpirun ${MPIEXEC_EXECUTABLE})
  foreach(s ${M_SET})
    list(APPEND args --set ${s})
  endforeach()
  add_test(NAME ${name}
           COMMAND ${FSI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_ranks.py $<TARGET_FILE:sphfsi>
                   ${CMAKE_BINARY_DIR}/tests/mpi/${name} ${PROJECT_SOURCE_DIR}/${M_DECK} ${args})
  # waiting ranks yield the core: the 4-rank runs oversubscribe the 2-core machine
  set(env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1")
  if(FSI_SANITIZE)
    list(APPEND env
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:fast_unwind_on_malloc=0"
      "OMPI_MCA_mca_base_component_disable_dlclose=1")
  endif()
  # three runs each (1, 2, 4 ranks): Release pass only
  set_tests_properties(${name} PROPERTIES LABELS "mpi;slow;${M_LABELS}" TIMEOUT 900
                       ENVIRONMENT "${env}" RUN_SERIAL TRUE)
  fsi_manifest_add(${name} mpi ${M_DECK} SET ${M_SET}) # the run manifest: its one-rank run
endfunction()

# elastic vibration (strain, kinetic and hourglass energy, tip)
fsi_add_mpi_test(mpi_oscillating_plate DECK cases/oscillating_plate/oscillating_plate.yml
  SET solver.end_time=0.02 output.snapshot_interval=0)
# J2 plasticity (history per particle)
# quadratic gradient weights (the ghosts' fits sent by their owners) with the energy form of
# hourglass control (its stress on B after the ghosts' F)
fsi_add_mpi_test(mpi_oscillating_plate_quadratic DECK cases/oscillating_plate/oscillating_plate.yml
  SET solver.end_time=0.02 output.snapshot_interval=0 bodies.0.gradient=quadratic
      bodies.0.hourglass_form=energy bodies.0.hourglass=10)
fsi_add_mpi_test(mpi_plastic_bar DECK cases/plastic_bar/plastic_bar.yml
  SET solver.end_time=1.2e-3 output.snapshot_interval=0)
# a total force shared over a region that spans ranks; 3D
fsi_add_mpi_test(mpi_bar_traction DECK cases/bar_traction/bar_traction.yml
  SET bodies.0.spacing=0.02 solver.end_time=3.0e-3 output.snapshot_interval=0)
# TLSPH with stress points: each rank keeps the points whose cell's lower corner it owns, their
# supports reach into a ghost band a spacing wider, and the ghosts' force shares go back to their
# owners (the 3D bar to 3 ms and the 2D plate in bending)
fsi_add_mpi_test(mpi_bar_traction_stress_points DECK cases/bar_traction/bar_traction.yml
  SET bodies.0.spacing=0.02 "bodies.0.regions.roller.box.max=[0.02,1,1]"
      "bodies.0.regions.end.box.min=[0.98,-1,-1]" solver.end_time=3.0e-3 output.snapshot_interval=0
      bodies.0.gradient=linear bodies.0.stress_points=true)
fsi_add_mpi_test(mpi_plate_stress_points DECK cases/plate_periods/plate_10_030.yml
  SET solver.end_time=0.1 bodies.0.gradient=linear bodies.0.stress_points=true)
# fracture: bonds across the cut break on both sides alike (counts exactly equal)
fsi_add_mpi_test(mpi_notched_strip DECK cases/notched_strip/notched_strip.yml
  SET solver.end_time=1.5e-3 output.snapshot_interval=0)
# free rotation: momentum and angular momentum summed over ranks
fsi_add_mpi_test(mpi_free_body DECK cases/free_body/free_body.yml SET output.snapshot_interval=0)
# pinball contact (the Gauss-Seidel sweeps stop together on the largest residual over the
# ranks): against rigid planes (each rank's own pinballs) the strip on a wall with Lagrange
# multipliers and with the penalty method, the block on the incline with Coulomb friction, and
# the 3D Hertz sphere (shell packing; linear gradients, quadratic ones run on one rank); between
# bodies split across ranks (the facing halves on different ranks: every pair through ghost
# pinballs) the two strips, the mismatched strips (redundant constraints) and the rubber rings.
# The rings only to 1e-4 s: their symmetric collision switches pairs on and off, which amplifies
# round-off about 100x every 30 probe rows from 1.2e-4 s (2 ranks against 1: 1e-10 at 1.6e-4 s,
# 1e-6 at 1.9e-4 s, 1e-4 at 2.1e-4 s of the momentum's range), as reordering the same sums on
# one rank would; to 1e-4 s (three quarters of the way to the largest compression) the worst
# is 2.7e-9.
fsi_add_mpi_test(mpi_contact_bar_wall DECK cases/contact/bar_wall.yml
  SET contact.self_contact=false output.snapshot_interval=0)
fsi_add_mpi_test(mpi_contact_bar_wall_penalty DECK cases/contact/bar_wall.yml
  SET contact.self_contact=false contact.method=penalty output.snapshot_interval=0)
fsi_add_mpi_test(mpi_contact_incline DECK cases/contact/incline.yml
  SET contact.self_contact=false solver.end_time=0.05 output.snapshot_interval=0)
fsi_add_mpi_test(mpi_contact_hertz DECK cases/contact/hertz.yml
  SET contact.self_contact=false bodies.0.gradient=linear output.snapshot_interval=0)
fsi_add_mpi_test(mpi_contact_two_bars DECK cases/contact/two_bars.yml
  SET contact.self_contact=false output.snapshot_interval=0)
fsi_add_mpi_test(mpi_contact_redundant DECK cases/contact/two_bars.yml
  SET contact.self_contact=false bodies.0.spacing=0.00125 bodies.1.spacing=0.005
      solver.end_time=1.5e-4 output.snapshot_interval=0)
fsi_add_mpi_test(mpi_contact_rings DECK cases/contact/rings.yml
  SET solver.end_time=1.0e-4 output.snapshot_interval=0)
# The PCG multiplier solve across ranks (contact_pcg.c: the multipliers of every rank one
# N_VParallel vector, the operator completed through the ghost pinballs, the active-set decisions
# reduced): the strip on the wall, the two strips, the mismatched strips (redundant constraints,
# the regularised solve) and the rings. Measured worst: 3.1e-10, 9.1e-12, 7.7e-12, 3.1e-9.
fsi_add_mpi_test(mpi_contact_bar_wall_pcg DECK cases/contact/bar_wall.yml
  SET contact.self_contact=false contact.solver=pcg output.snapshot_interval=0)
fsi_add_mpi_test(mpi_contact_two_bars_pcg DECK cases/contact/two_bars.yml
  SET contact.self_contact=false contact.solver=pcg output.snapshot_interval=0)
fsi_add_mpi_test(mpi_contact_redundant_pcg DECK cases/contact/two_bars.yml
  SET contact.self_contact=false contact.solver=pcg bodies.0.spacing=0.00125
      bodies.1.spacing=0.005 solver.end_time=1.5e-4 output.snapshot_interval=0)
fsi_add_mpi_test(mpi_contact_rings_pcg DECK cases/contact/rings.yml
  SET contact.solver=pcg solver.end_time=1.0e-4 output.snapshot_interval=0)
# fracture and self-contact across ranks (fragments of a torn strip meet again; a pinball's bonds
# to another rank's pinballs asked by global id). The deck's halves fly apart symmetrically, so its
# net plane force and momentum are zero to round-off and cannot be compared relatively: the test
# adds a drift of 2 m/s, which makes them finite (whole run, 6615 steps).
fsi_add_mpi_test(mpi_contact_fragments DECK cases/contact/fragments.yml
  SET "bodies.0.initial.velocity=[\"10 * (2 * step(x - 0.1) - 1) + 2\", \"0\"]"
      output.snapshot_interval=0)
# WCSPH fluids and their walls (core/decomp.h: particles migrate to the rank whose region holds
# them at every list rebuild, regions recut by neighbour counts every 10 builds, ghosts within
# (2 + skin) h): the four fluid case tests at their reduced resolutions (same SETs as
# tests/cases/fluid.cmake). Measured worst against one rank: 3.5e-11 (2D tank, 4824 steps),
# 1.2e-12 (2D dam break, 2277 steps), 4.7e-14 (3D tank), 8.2e-12 (SPHERIC P1 pressure, 1097
# steps with snapshots written by a changing number of particles per rank).
fsi_add_mpi_test(mpi_hydrostatic_tank_2d DECK cases/hydrostatic_tank_2d/hydrostatic_tank_2d.yml
  SET bodies.0.spacing=0.04 bodies.1.spacing=0.04 "bodies.0.material.sound_speed=31.3"
      "bodies.1.geometry.0.box.min=[-0.12,-0.12]" "bodies.1.geometry.0.box.max=[1.12,1.2]"
      "probes.0.point=[0.5,0.04]" output.snapshot_interval=0)
# the sampled probes (sensors: the two sums reduced, then their ratio; forces on the walls
# summed over the ranks' owned walls), to 1 s: measured worst 1.2e-12 (a sensor on 4 ranks)
fsi_add_mpi_test(mpi_hydrostatic_tank_2d_sensors
  DECK cases/hydrostatic_tank_2d/hydrostatic_tank_2d_sensors.yml
  SET bodies.0.spacing=0.04 bodies.1.spacing=0.04
      "bodies.1.geometry.0.box.min=[-0.12,-0.12]" "bodies.1.geometry.0.box.max=[1.12,1.5]"
      solver.end_time=1.0 output.snapshot_interval=0)
fsi_add_mpi_test(mpi_dam_break_2d DECK cases/dam_break_2d/dam_break_2d.yml
  SET bodies.0.spacing=0.05 bodies.1.spacing=0.05 "bodies.0.material.sound_speed=44.3"
      "bodies.1.geometry.0.box.min=[-0.15,-0.15]" "bodies.1.geometry.0.box.max=[4.15,3.0]"
      output.snapshot_interval=0)
fsi_add_mpi_test(mpi_hydrostatic_tank_3d DECK cases/hydrostatic_tank_3d/hydrostatic_tank_3d.yml
  SET bodies.0.spacing=0.05 bodies.1.spacing=0.05
      "bodies.1.geometry.0.box.min=[-0.15,-0.15,-0.15]" "bodies.1.geometry.0.box.max=[0.65,0.6,0.65]"
      "probes.0.point=[0.25,0.05,0.25]" output.snapshot_interval=0)
fsi_add_mpi_test(mpi_spheric_test2 DECK cases/spheric_test2/spheric_test2.yml
  SET bodies.0.spacing=0.05 bodies.1.spacing=0.05
      "bodies.1.geometry.0.box.min=[-0.15,-0.65,-0.15]" "bodies.1.geometry.0.box.max=[3.37,0.65,1.15]"
      "probes.0.point=[2.40,0,0.021]" "probes.1.point=[2.40,0,0.101]"
      solver.end_time=0.5 output.snapshot_interval=0.1)

# What is not decomposed is refused on 2 ranks with exit status 2 and the deck's key, before
# anything is written.
function(fsi_add_mpi_refusal name)
  cmake_parse_arguments(M "" "DECK;MATCH" "SET" ${ARGN})
  set(out ${CMAKE_BINARY_DIR}/tests/mpi/${name})
  set(sets "")
  foreach(x ${M_SET})
    string(APPEND sets " --set ${x}")
  endforeach()
  add_test(NAME ${name}
           COMMAND sh -c "rm -rf '${out}'; o=$(${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:sphfsi> run ${PROJECT_SOURCE_DIR}/${M_DECK}${sets} --out '${out}' 2>&1); rc=$?; echo \"$o\"; test $rc -eq 2 && echo \"$o\" | grep -q -e '${M_MATCH}' && test ! -e '${out}'")
  set_tests_properties(${name} PROPERTIES LABELS "mpi" TIMEOUT 120
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endfunction()
# Fluid-structure coupling, method wall (coupling.h fsi_coupling_decompose: the solids split by
# TLSPH's fixed bisection, the mirrors moving with the fluid's walls, x/v to the mirrors and the
# fluid's force back through a plan rebuilt with the fluid's lists): the coupled case tests,
# shortened. Measured worst against one rank: 2.0e-12 (gate to 0.05 s, 1475 steps of 15
# substeps), 5.7e-11 (plate, 0.02 s), 8.1e-12 (obstacle, 0.05 s), 6.8e-13 (3D column on a
# plate, 0.05 s).
fsi_add_mpi_test(mpi_elastic_gate_2d DECK cases/elastic_gate/elastic_gate.yml
  SET bodies.0.spacing=0.0025 bodies.1.spacing=0.0025 "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]"
      "bodies.1.geometry.0.box.max=[0.5075,0.2]" solver.end_time=0.05 output.snapshot_interval=0)
fsi_add_mpi_test(mpi_hydrostatic_plate_2d DECK cases/hydrostatic_plate/hydrostatic_plate.yml
  SET bodies.0.spacing=0.04 bodies.1.spacing=0.04 "bodies.1.geometry.0.box.min=[-0.12,0]"
      "bodies.1.geometry.0.box.max=[1.12,2.2]" bodies.2.spacing=0.0125
      "bodies.2.geometry.0.box.min=[-0.05,-0.05]" "bodies.2.geometry.0.box.max=[1.05,0]"
      solver.end_time=0.02 output.snapshot_interval=0)
fsi_add_mpi_test(mpi_elastic_obstacle_2d DECK cases/elastic_obstacle/elastic_obstacle.yml
  SET bodies.0.spacing=0.004 bodies.1.spacing=0.004 "bodies.1.geometry.0.box.min=[-0.012,-0.012]"
      "bodies.1.geometry.0.box.max=[0.596,0.4]" solver.end_time=0.05 output.snapshot_interval=0)
fsi_add_mpi_test(mpi_column_plate_3d DECK cases/column_plate_3d/column_plate_3d.yml
  SET solver.end_time=0.05 output.snapshot_interval=0)
# Method pinball (the mirrors as above, and the fluid-solid pinball pairs through the contact
# layer's ghost pinballs across ranks): the reduced gate at the default pinball radius (0.25 dp) to
# 0.05 s, and with pinballs of 0.5 dp, which the multipliers hold from 0.009 s on (2-8 pairs a
# step), to 0.0115 s: each impulse answers a gap over the half step (lambda ~ g / dt), so the
# ranks' round-off in the positions grows by about 1/(c0 dt) at every contact and a longer window
# leaves the rank-invariance tolerance (1e-6 of the force by 0.014 s).
fsi_add_mpi_test(mpi_elastic_gate_2d_pinball DECK cases/elastic_gate/elastic_gate.yml
  SET bodies.0.spacing=0.0025 bodies.1.spacing=0.0025 "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]"
      "bodies.1.geometry.0.box.max=[0.5075,0.2]" solver.end_time=0.05 output.snapshot_interval=0
      coupling.method=pinball)
fsi_add_mpi_test(mpi_elastic_gate_2d_pinball_held DECK cases/elastic_gate/elastic_gate.yml
  SET bodies.0.spacing=0.0025 bodies.1.spacing=0.0025 "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]"
      "bodies.1.geometry.0.box.max=[0.5075,0.2]" solver.end_time=0.0115 output.snapshot_interval=0
      output.probe_interval=0.0005 coupling.method=pinball coupling.radius_factor=0.5)

# The classic UL solid (solid_ulsph/ulsph.h fsi_ulsph_decompose: owners fixed by the bisection,
# ghosts within the support chosen again at every search, watched pairs across ranks by gid):
# the seed study's UL cases, shortened. Measured worst against one rank: 1.1e-11 (bar, plain UL,
# 4761 steps), 4.4e-12 (plate with conservative smoothing), 7.6e-14 (artificial stress), 3.9e-13
# (the large bending that tears 79 watched pairs by 0.03 s: counts equal).
fsi_add_mpi_test(mpi_seed_bar_traction_ul DECK cases/seed_study/bar_traction_ul.yml
  SET bodies.0.spacing=0.025 "bodies.0.regions.roller.box.max=[0.025,1,1]"
      "bodies.0.regions.end.box.min=[0.975,-1,-1]" output.snapshot_interval=0)
fsi_add_mpi_test(mpi_seed_plate_ul_cs DECK cases/seed_study/plate_ul.yml
  SET output.snapshot_interval=0 solver.end_time=0.1 bodies.0.spacing=0.0025
      bodies.0.stabilisation.type=conservative_smoothing bodies.0.stabilisation.alpha=0.1)
fsi_add_mpi_test(mpi_seed_plate_large_ul_as DECK cases/seed_study/plate_ul.yml
  SET output.snapshot_interval=0 solver.end_time=0.02
      bodies.0.stabilisation.type=artificial_stress bodies.0.stabilisation.eta=0.3
      bodies.0.viscosity.alpha=1 bodies.0.viscosity.beta=1
      "bodies.0.initial.velocity.1=${_plate_vf005}")
fsi_add_mpi_test(mpi_seed_plate_large_ul DECK cases/seed_study/plate_ul.yml
  SET output.snapshot_interval=0 solver.end_time=0.03 bodies.0.spacing=0.0025
      "bodies.0.initial.velocity.1=${_plate_vf005}")
fsi_add_mpi_refusal(mpi_refuse_ul_stress_points DECK cases/seed_study/plate_ul.yml
  SET bodies.0.stabilisation.type=stress_points
  MATCH "stabilisation.type.: a ul_solid.s stress points run on one rank only")

# Tiers (tests/cases/CMakeLists.txt): the refusals run under the sanitizers in the CI tier.
set_property(TEST mpi_refuse_ul_stress_points APPEND PROPERTY LABELS asan)
# Label `long` (scripts/test.sh --full only; each runs alone): MPI comparisons a cheaper one of the
# same module stands for in the CI tier - the 3D dam break (mpi_hydrostatic_tank_3d), the fracture
# with self-contact (mpi_notched_strip, restart_contact_fragments_np2_to_np1), the 3D coupled column
# (mpi_hydrostatic_plate_2d, mpi_elastic_gate_2d), the UL bar (mpi_seed_plate_ul_cs), the 3D bar
# under traction (mpi_oscillating_plate), the PCG solves (mpi_contact_two_bars_pcg,
# mpi_contact_bar_wall_pcg).
set_property(TEST mpi_spheric_test2 mpi_contact_fragments mpi_column_plate_3d
             mpi_seed_bar_traction_ul mpi_bar_traction mpi_contact_redundant_pcg
             mpi_contact_rings_pcg APPEND PROPERTY LABELS long)

fsi_manifest_flush() # the run manifest's lines of these tests, with their labels as set above
