# qCoarsen (seed 4.3): local attribute-aware quad simplification.
qmp_add_test(test_qcoarsen)
# the linear split of elephant.off to 1/4 (Surface_mesh); the long variant adds Polyhedron_3 and fandisk with features
qmp_add_test(test_qcoarsen_data DATA ARGS 4)
qmp_add_test(test_qcoarsen_data_long SOURCES test_qcoarsen_data.cpp DATA ARGS 4 all LABELS long)
