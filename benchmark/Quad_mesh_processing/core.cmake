# Benchmarks of the quad-mesh core.
qmp_add_benchmark(bench_core)
