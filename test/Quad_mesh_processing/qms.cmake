# QMS: global quad simplification (seed 4.2).
qmp_add_test(test_qms)
