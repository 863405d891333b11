# Pinball contact benchmarks (issue 4; src/contact/contact.h).
fsi_add_case_test(contact_bar_wall DECK cases/contact/bar_wall.yml CHECK check_contact.py
  ARGS --case wall)
# the penalty method on the same strip, for contrast (its penetration is reported, not zero)
fsi_add_case_test(contact_bar_wall_penalty DECK cases/contact/bar_wall.yml CHECK check_contact.py
  SET contact.method=penalty ARGS --case wall)
fsi_add_case_test(contact_two_bars DECK cases/contact/two_bars.yml CHECK check_contact.py
  ARGS --case bars)
# the penalty method on the two strips and the rings, for the side-by-side record (cases/README.md)
fsi_add_case_test(contact_two_bars_penalty DECK cases/contact/two_bars.yml CHECK check_contact.py
  SET contact.method=penalty ARGS --case bars)
# Coulomb friction: a block slides down a 30 deg incline with mu = 0.3 (a within 3 %), and
# sticks with mu = 0.7 > tan 30 deg.
fsi_add_case_test(contact_incline_slide DECK cases/contact/incline.yml CHECK check_contact.py
  ARGS --case slide)
fsi_add_case_test(contact_incline_stick DECK cases/contact/incline.yml CHECK check_contact.py
  SET contact.friction=0.7 ARGS --case stick)
# Colliding rubber rings (Gray, Monaghan & Swift 2001), TLSPH + LM contact: rebound without
# numerical fracture, momentum to 1e-12.
fsi_add_case_test(contact_rings DECK cases/contact/rings.yml CHECK check_contact.py
  SET output.snapshot_interval=0 ARGS --case rings)
fsi_add_case_test(contact_rings_penalty DECK cases/contact/rings.yml CHECK check_contact.py
  SET output.snapshot_interval=0 contact.method=penalty ARGS --case rings)
# Failure modes of pinball LM (issue 4): redundant constraints -- a fine striker (dp/4) on a coarse
# target, four pinballs on each target pinball: the velocities still swap, momentum to 1e-12 --
# and slow progressive penetration in long sliding contact (none over a 17-spacing slide).
fsi_add_case_test(contact_redundant_mismatched DECK cases/contact/two_bars.yml
  CHECK check_contact.py SET bodies.0.spacing=0.00125 bodies.1.spacing=0.005 ARGS --case bars)
fsi_add_case_test(contact_sliding_no_creep DECK cases/contact/sliding.yml CHECK check_contact.py
  ARGS --case sliding)
# The PCG active-set solver on the same benchmarks (frictionless).
fsi_add_case_test(contact_bar_wall_pcg DECK cases/contact/bar_wall.yml CHECK check_contact.py
  SET contact.solver=pcg ARGS --case wall)
fsi_add_case_test(contact_redundant_mismatched_pcg DECK cases/contact/two_bars.yml
  CHECK check_contact.py SET bodies.0.spacing=0.00125 bodies.1.spacing=0.005 contact.solver=pcg
  ARGS --case bars)
# Fragments of a fractured strip collide: self-contact keeps them apart (>= 0.5 dp).
fsi_add_case_test(contact_fragments DECK cases/contact/fragments.yml CHECK check_contact.py
  ARGS --case fragments)
# Hertz impact of an elastic sphere on a rigid plane (Johnson 1985; cases/contact/hertz.yml): peak force and contact
# time within 10 % of quasi-static Hertz from the deck's values (deck as is: R/10, shell packing,
# quadratic gradients; cases/README.md for R/20 and the lattice sphere).
fsi_add_case_test(contact_hertz DECK cases/contact/hertz.yml CHECK check_hertz.py TIMEOUT 300)
