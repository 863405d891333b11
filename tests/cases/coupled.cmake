# Fluid-structure coupling (issue 5; src/coupling/coupling.h), label `coupled`.
# Hydrostatic water column on a clamped plate, reduced: fluid dp 0.04, plate 4 particles thick,
# 0.3 s (1.7 acoustic periods of the column). The plate's compliance (mean deflection per mean
# load) is compared with the same TLSPH plate run alone under the water's pressure (--dry: TLSPH
# at 4 layers deflects 1.22x the thin-plate value, cases/README.md), the fluid force with the column's weight
# and momentum change; no fluid particle gets inside the plate. Slow (27 s in Release, 260 s under
# the sanitizers: 620 plate substeps per fluid step); its first 0.02 s run in every pass
# (hydrostatic_plate_2d_short, invariants only). Label verification: its band compares one sphfsi
# model with another (the coupled plate with the dry one); the analytic value is asserted by
# hydrostatic_plate_2d_dry.
fsi_add_case_test(hydrostatic_plate_2d DECK cases/hydrostatic_plate/hydrostatic_plate.yml
  CHECK check_coupled.py LABELS "coupled;slow;verification"
  SET bodies.0.spacing=0.04 bodies.1.spacing=0.04 "bodies.1.geometry.0.box.min=[-0.12,0]"
      "bodies.1.geometry.0.box.max=[1.12,2.2]" bodies.2.spacing=0.0125
      "bodies.2.geometry.0.box.min=[-0.05,-0.05]" "bodies.2.geometry.0.box.max=[1.05,0]"
      solver.end_time=0.3 output.snapshot_interval=0
  ARGS --case plate --dry)
# The deck's plate alone at the deck's resolution (16 particles through t, default settings) under
# the water's static load: its static mid-span deflection against the plane-strain continuum's
# 1.030 q L^4 / (384 D), within 5 % (tests/cases/check_plate_static.py). About 4 minutes on a core.
fsi_add_case_test(hydrostatic_plate_2d_dry DECK cases/hydrostatic_plate/hydrostatic_plate_dry.yml
  CHECK check_plate_static.py LABELS long TIMEOUT 1800)
# ... and at 8 particles through t (the CI tier's; about 25 s), the same band.
fsi_add_case_test(hydrostatic_plate_2d_dry_reduced DECK cases/hydrostatic_plate/hydrostatic_plate_dry.yml
  CHECK check_plate_static.py LABELS slow
  SET bodies.0.spacing=0.00625 "bodies.0.geometry.0.box.min=[-0.053125,-0.05]"
      "bodies.0.geometry.0.box.max=[1.053125,0]" "bodies.0.regions.wetted.box.min=[0,-0.00625]")
fsi_add_case_test(hydrostatic_plate_2d_short DECK cases/hydrostatic_plate/hydrostatic_plate.yml
  CHECK check_coupled.py LABELS coupled
  SET bodies.0.spacing=0.04 bodies.1.spacing=0.04 "bodies.1.geometry.0.box.min=[-0.12,0]"
      "bodies.1.geometry.0.box.max=[1.12,2.2]" bodies.2.spacing=0.0125
      "bodies.2.geometry.0.box.min=[-0.05,-0.05]" "bodies.2.geometry.0.box.max=[1.05,0]"
      solver.end_time=0.02 output.snapshot_interval=0
  ARGS --case invariants)
# The same reduced plate with the pinball coupling (fluid-solid pinball pairs with Lagrange
# multipliers, docs/coupling.md): the same bands against the same dry plate (slow: 37 s in
# Release), and its first 0.02 s in every pass (invariants: no fluid inside the plate, mass).
fsi_add_case_test(hydrostatic_plate_2d_pinball DECK cases/hydrostatic_plate/hydrostatic_plate.yml
  CHECK check_coupled.py LABELS "coupled;slow"
  SET coupling.method=pinball bodies.0.spacing=0.04 bodies.1.spacing=0.04
      "bodies.1.geometry.0.box.min=[-0.12,0]" "bodies.1.geometry.0.box.max=[1.12,2.2]"
      bodies.2.spacing=0.0125 "bodies.2.geometry.0.box.min=[-0.05,-0.05]"
      "bodies.2.geometry.0.box.max=[1.05,0]" solver.end_time=0.3 output.snapshot_interval=0
  ARGS --case plate --dry)
fsi_add_case_test(hydrostatic_plate_2d_pinball_short DECK cases/hydrostatic_plate/hydrostatic_plate.yml
  CHECK check_coupled.py LABELS coupled
  SET coupling.method=pinball bodies.0.spacing=0.04 bodies.1.spacing=0.04
      "bodies.1.geometry.0.box.min=[-0.12,0]" "bodies.1.geometry.0.box.max=[1.12,2.2]"
      bodies.2.spacing=0.0125 "bodies.2.geometry.0.box.min=[-0.05,-0.05]"
      "bodies.2.geometry.0.box.max=[1.05,0]" solver.end_time=0.02 output.snapshot_interval=0
  ARGS --case invariants)
# Dam break through an elastic gate, reduced: fluid dp 2.5 mm (the gate keeps 4 particles through
# its thickness), to 0.2 s (past the peak): peak u_x and its time against the published numerical
# curves (Khayyer 2018, Yang 2012, Ng 2020: 0.0390-0.0427 m at 0.115-0.120 s, each widened by
# 10 % / 15 %), no fluid inside the gate, fluid mass constant.
fsi_add_case_test(elastic_gate_2d DECK cases/elastic_gate/elastic_gate.yml
  CHECK check_coupled.py LABELS coupled
  SET bodies.0.spacing=0.0025 bodies.1.spacing=0.0025 "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]"
      "bodies.1.geometry.0.box.max=[0.5075,0.2]" solver.end_time=0.2 output.snapshot_interval=0
  ARGS --case gate --ref numerical)
# The reduced gate with the pinball coupling: the same bands (slow: 25 s in Release).
fsi_add_case_test(elastic_gate_2d_pinball DECK cases/elastic_gate/elastic_gate.yml
  CHECK check_coupled.py LABELS "coupled;slow"
  SET coupling.method=pinball bodies.0.spacing=0.0025 bodies.1.spacing=0.0025
      "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]" "bodies.1.geometry.0.box.max=[0.5075,0.2]"
      solver.end_time=0.2 output.snapshot_interval=0
  ARGS --case gate --ref numerical)
# The deck's resolution (fluid dp 1.25 mm) to 0.16 s: the peak u_x against the experiment's
# 0.0464 m within 15 % (the issue's band; the time band is missed, cases/README.md).
fsi_add_case_test(elastic_gate_2d_full DECK cases/elastic_gate/elastic_gate.yml
  CHECK check_coupled.py LABELS "coupled;slow"
  SET solver.end_time=0.16 output.snapshot_interval=0
  ARGS --case gate --band 0.15)
# Dam break on an elastic obstacle (Walhorn 2005 / Idelsohn 2008), reduced: fluid dp 4 mm (the
# obstacle keeps 6 particles across), the whole window to 0.6 s: the first peak of the top's u_x
# within 5 % and 0.01 s of the published curves', then the top within 0.01 m of their envelope and
# never upstream, no fluid inside the obstacle (about 20 s Release; no experiment exists).
fsi_add_case_test(elastic_obstacle_2d DECK cases/elastic_obstacle/elastic_obstacle.yml
  CHECK check_coupled.py LABELS coupled
  SET bodies.0.spacing=0.004 bodies.1.spacing=0.004 "bodies.1.geometry.0.box.min=[-0.012,-0.012]"
      "bodies.1.geometry.0.box.max=[0.596,0.4]" solver.end_time=0.6 output.snapshot_interval=0
  ARGS --case obstacle)
# The same with the pinball coupling (issue 20 item 4 asks it of both methods; 20 s).
fsi_add_case_test(elastic_obstacle_2d_pinball DECK cases/elastic_obstacle/elastic_obstacle.yml
  CHECK check_coupled.py LABELS coupled
  SET bodies.0.spacing=0.004 bodies.1.spacing=0.004 "bodies.1.geometry.0.box.min=[-0.012,-0.012]"
      "bodies.1.geometry.0.box.max=[0.596,0.4]" solver.end_time=0.6 output.snapshot_interval=0
      coupling.method=pinball
  ARGS --case obstacle)
# 3D: a water column collapsing onto a flexible plate in a tank (deck resolution, to 0.35 s,
# past the plate's peak at 0.29 s; slow: 40 s in Release, left out of the sanitizer pass, whose
# 3D coupling code the unit test covers): the invariants and the plate bent downstream.
fsi_add_case_test(column_plate_3d DECK cases/column_plate_3d/column_plate_3d.yml
  CHECK check_coupled.py LABELS "coupled;slow"
  SET solver.end_time=0.35 output.snapshot_interval=0
  ARGS --case column3d)
# Its first 0.16 s (the column falling, the surge reaching the plate at about 0.12 s) in the CI
# tier, where the full run is label long: the invariants only (no fluid inside the plate, action =
# reaction at every fluid step, the fluid's mass).
fsi_add_case_test(column_plate_3d_short DECK cases/column_plate_3d/column_plate_3d.yml
  CHECK check_coupled.py LABELS "coupled;slow"
  SET solver.end_time=0.16 output.snapshot_interval=0
  ARGS --case invariants)
# The 3D column with the pinball coupling (issue 21): its first 0.16 s in the CI tier (the
# invariants), the whole run with the wall method's band (label long).
fsi_add_case_test(column_plate_3d_pinball_short DECK cases/column_plate_3d/column_plate_3d.yml
  CHECK check_coupled.py LABELS "coupled;slow"
  SET solver.end_time=0.16 output.snapshot_interval=0 coupling.method=pinball
  ARGS --case invariants)
fsi_add_case_test(column_plate_3d_pinball DECK cases/column_plate_3d/column_plate_3d.yml
  CHECK check_coupled.py LABELS "coupled;slow;long"
  SET solver.end_time=0.35 output.snapshot_interval=0 coupling.method=pinball
  ARGS --case column3d)
# The gate across a 3D tank (cases/elastic_gate_3d), both methods (check_methods.py runs the
# pinball one): their invariants, and the pinball run's peak free-end u_x and its time within
# 10 % of the wall run's (label verification: the two are sphfsi models; about 10 minutes).
fsi_add_case_test(elastic_gate_3d_methods DECK cases/elastic_gate_3d/elastic_gate_3d.yml
  CHECK check_methods.py LABELS "coupled;slow;long;verification" TIMEOUT 3600
  SET output.snapshot_interval=0
  ARGS --probe tip --component u_x --band 0.10)
# The second multirate path, ARKODE MRIStep (fluid slow, gate fast; docs/coupling.md), on the
# reduced gate: the same bands as elastic_gate_2d (slow: 3x the own substepping's cost), and a
# short run of it in every pass (sanitizers included) for the invariants only.
fsi_add_case_test(elastic_gate_2d_mri DECK cases/elastic_gate/elastic_gate.yml
  CHECK check_coupled.py LABELS "coupled;slow"
  SET bodies.0.spacing=0.0025 bodies.1.spacing=0.0025 "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]"
      "bodies.1.geometry.0.box.max=[0.5075,0.2]" solver.end_time=0.2 output.snapshot_interval=0
      solver.integrator=arkode_mri
  ARGS --case gate --ref numerical)
# MRIStep with the pinball coupling (the multipliers on each step's end state; pinballs of 0.5 dp,
# which hold fluid particles from 0.009 s on): the invariants to 0.012 s.
fsi_add_case_test(elastic_gate_2d_mri_pinball_short DECK cases/elastic_gate/elastic_gate.yml
  CHECK check_coupled.py LABELS coupled
  SET bodies.0.spacing=0.0025 bodies.1.spacing=0.0025 "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]"
      "bodies.1.geometry.0.box.max=[0.5075,0.2]" solver.end_time=0.012 output.snapshot_interval=0
      output.probe_interval=0.0005 solver.integrator=arkode_mri coupling.method=pinball
      coupling.radius_factor=0.5
  ARGS --case invariants)
fsi_add_case_test(elastic_gate_2d_mri_short DECK cases/elastic_gate/elastic_gate.yml
  CHECK check_coupled.py LABELS coupled
  SET bodies.0.spacing=0.0025 bodies.1.spacing=0.0025 "bodies.1.geometry.0.box.min=[-0.0075,-0.0075]"
      "bodies.1.geometry.0.box.max=[0.5075,0.2]" solver.end_time=0.01 output.snapshot_interval=0
      output.probe_interval=0.0005 solver.integrator=arkode_mri
  ARGS --case invariants)
