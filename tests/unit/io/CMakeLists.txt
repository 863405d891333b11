fsi_add_unit_test(test_params SOURCES test_params.c LIBS fsi_io)
