# Tests of the transactional quad-mesh operators (collapse_diagonal, remove_doublet(s), collapse_polychord)
# and of the lookup table of their plans (Flat_hash_map).
qmp_add_test(test_operators_exact)
qmp_add_test(test_operators_random DATA ARGS ${QMP_RANDOM_ATTEMPTS})
qmp_add_test(test_operators_random_long SOURCES test_operators_random.cpp ARGS 200000 100 LABELS long DATA)
qmp_add_test(test_operators_features)
qmp_add_test(test_operators_rotate)
qmp_add_test(test_operators_flat_map)
# qcoarsen()'s partitioned start (remove and add faces, a second thread): here, in a suite that the
# sanitized build runs
qmp_add_test(test_operators_partition)
