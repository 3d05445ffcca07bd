# Feature curves from point sets (seed chapter 3).
qmp_add_test(test_feature_bspline_fit)
qmp_add_test(test_feature_completion)
# Not in the sanitized run (399 s there against 19.5 s in Release): its stages run under the
# sanitizers in test_feature_robustness (clean clouds, parallel = sequential) and
# test_feature_noise (the noisy path).
qmp_add_test(test_feature_curves_shapes LABELS default no_sanitizer)
qmp_add_test(test_feature_robustness)
if(TARGET qmp)
  qmp_add_test(test_feature_qmp_cli)
endif()
qmp_add_test(test_feature_noise)

# The sanitized build is -O0 (scripts/test.sh); the feature-curve tests spend their time in
# small Eigen fits that -O0 makes more than 20 times slower (test_feature_curves_shapes: 19.5 s
# in Release, over 6 min at -O0 with ASan + UBSan), so this suite is compiled at -O1 there.
set(QMP_SANITIZE_FLAGS_feature_curves -O1)
