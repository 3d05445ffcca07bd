# Tests of merge_quad_edge (qeMerge).
qmp_add_test(test_operators_qemerge ARGS ${QMP_RANDOM_ATTEMPTS})
qmp_add_test(test_operators_qemerge_long SOURCES test_operators_qemerge.cpp ARGS 200000 LABELS long)
# Tests of split_polychord and pillow_edge_loop.
qmp_add_test(test_operators_refine ARGS ${QMP_RANDOM_ATTEMPTS})
qmp_add_test(test_operators_refine_long SOURCES test_operators_refine.cpp ARGS 200000 LABELS long)
