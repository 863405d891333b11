fsi_add_unit_test(test_tlsph SOURCES test_tlsph.c LIBS fsi_solid_tlsph)
