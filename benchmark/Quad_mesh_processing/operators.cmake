# Throughput of the transactional quad-mesh operators vs CGAL Euler::collapse_edge (issue 3).
qmp_add_benchmark(bench_operators)
