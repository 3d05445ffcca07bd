# Simplification-based remeshing (seed 4.5).
qmp_add_test(test_remesh_by_simplification)
qmp_add_test(test_improve_valences)
