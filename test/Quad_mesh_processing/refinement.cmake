# Tests of merge_quad_edge (qeMerge).
qmp_add_test(test_operators_qemerge)
qmp_add_test(test_operators_qemerge_long SOURCES test_operators_qemerge.cpp ARGS 200000 LABELS long)
