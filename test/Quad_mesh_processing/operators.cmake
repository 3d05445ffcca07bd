# Tests of the transactional quad-mesh operators (collapse_diagonal, remove_doublet(s)).
qmp_add_test(test_operators_exact)
