# qCoarsen speed and quality vs CGAL Garland-Heckbert edge collapse; its quality over two sets of meshes.
qmp_add_benchmark(bench_qcoarsen)
qmp_add_benchmark(bench_qcoarsen_quality)
