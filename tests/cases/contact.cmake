# Pinball contact benchmarks (issue 4; src/contact/contact.h).
fsi_add_case_test(contact_bar_wall DECK cases/contact/bar_wall.yml CHECK check_contact.py
  ARGS --case wall)
# the penalty method on the same strip, for contrast (its penetration is reported, not zero)
fsi_add_case_test(contact_bar_wall_penalty DECK cases/contact/bar_wall.yml CHECK check_contact.py
  SET contact.method=penalty ARGS --case wall)
fsi_add_case_test(contact_two_bars DECK cases/contact/two_bars.yml CHECK check_contact.py
  ARGS --case bars)
