# qCoarsen (seed 4.3): local attribute-aware quad simplification.
qmp_add_test(test_qcoarsen)
