# Simplification-based remeshing vs CGAL's isotropic remeshing.
qmp_add_benchmark(bench_remesh)
