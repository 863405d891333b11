# Capped runs (no tests): rows of the run manifest that only tools/compare_runs.sh runs, so that
# every shipped deck is run by the restructuring guard's default mode -- the decks of cases/ whose
# only case tests are labelled long or slow, and the bench decks -- cut short with
# solver.end_time (solver.max_steps is no cap: a deck that needs more steps is refused, exit 2)
# to a few seconds each in Release; snapshot_interval = end_time writes the first and last states.
# about 200 steps of 8.0e-7 s (5504 particles)
fsi_add_capped_run(capped_cantilever_3d DECK cases/cantilever_3d/cantilever_3d.yml
  SET solver.end_time=1.6e-4 output.snapshot_interval=1.6e-4)
# about 190 fluid steps of 1.07e-4 s (30631 particles, coupled)
fsi_add_capped_run(capped_column_plate_3d DECK cases/column_plate_3d/column_plate_3d.yml
  SET solver.end_time=0.02 output.snapshot_interval=0.02)
# the plane-strain strip with plain UL as shipped (its tests change the stabilisation): about
# 3000 of its 11900 steps of 6.6e-7 s (1000 particles)
fsi_add_capped_run(capped_seed_bar_traction_ul_2d DECK cases/seed_study/bar_traction_ul_2d.yml
  SET solver.end_time=2e-3 output.snapshot_interval=2e-3)
# 100 steps of 2e-7 s (33750 particles)
fsi_add_capped_run(capped_bench_beam_3d DECK bench/beam_3d.yml
  SET solver.end_time=2e-5 output.snapshot_interval=2e-5)
# about 20 steps of 2.6e-7 s (128000 particles, pinball contact)
fsi_add_capped_run(capped_bench_contact_blocks_3d DECK bench/contact_blocks_3d.yml
  SET solver.end_time=5.2e-6 output.snapshot_interval=5.2e-6)
# about 320 steps of 1.6e-4 s (3426 particles)
fsi_add_capped_run(capped_bench_dam_break_2d_pysph DECK bench/dam_break_2d_pysph.yml
  SET solver.end_time=0.05 output.snapshot_interval=0.05)
# about 20 steps of 2.0e-4 s (176786 particles)
fsi_add_capped_run(capped_bench_dam_break_3d_pysph DECK bench/dam_break_3d_pysph.yml
  SET solver.end_time=4e-3 output.snapshot_interval=4e-3)
