# qCoarsen speed and quality vs CGAL Garland-Heckbert edge collapse.
qmp_add_benchmark(bench_qcoarsen)
