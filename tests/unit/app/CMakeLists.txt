# SPDX-License-Identifier: MIT
# The application layer (src/app): the body method tables, the probe table, the integrator table.
fsi_add_unit_test(test_app_tables SOURCES test_app_tables.c LIBS fsi_app)
