# qCoarsen (seed 4.3): local attribute-aware quad simplification.
qmp_add_test(test_qcoarsen)
# the linear split of elephant.off to 1/4 (Surface_mesh); the long variant adds Polyhedron_3 and fandisk with features
# Release run only (218 s at -O0 with the sanitizers): test_qcoarsen runs the same code on
# generated meshes under them.
qmp_add_test(test_qcoarsen_data DATA ARGS 4 LABELS default no_sanitizer)
qmp_add_test(test_qcoarsen_data_long SOURCES test_qcoarsen_data.cpp DATA ARGS 4 all LABELS long)
