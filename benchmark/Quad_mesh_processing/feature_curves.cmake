# Feature curves from point sets: accuracy and speed against CGAL's VCM.
qmp_add_benchmark(bench_feature_curves)
