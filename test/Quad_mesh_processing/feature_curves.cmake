# Feature curves from point sets (seed chapter 3).
qmp_add_test(test_feature_bspline_fit)
qmp_add_test(test_feature_curves_shapes)
qmp_add_test(test_feature_robustness)
qmp_add_test(test_feature_qmp_cli)
qmp_add_test(test_feature_noise)
