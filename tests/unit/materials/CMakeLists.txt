fsi_add_unit_test(test_materials SOURCES test_materials.c LIBS fsi_materials)
