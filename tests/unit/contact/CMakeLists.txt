# SPDX-License-Identifier: MIT
# The pinball contact layer (contact/contact.h).
fsi_add_unit_test(test_contact SOURCES test_contact.c LIBS fsi_contact)
