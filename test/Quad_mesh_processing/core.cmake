# Tests of the quad-mesh core (package foundation).
qmp_add_test(test_core_generators)
qmp_add_test(test_core_statistics)
qmp_add_test(test_core_data DATA)
qmp_add_test(test_qmp_cli DATA)

# Downstream use of the installed package (find_package + CGAL::Quad_mesh_processing).
if(NOT QMP_SANITIZE)
  add_test(NAME test_downstream_install
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/downstream-test
                   -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream.cmake)
  set_tests_properties(test_downstream_install PROPERTIES LABELS "default;no_sanitizer")
endif()
qmp_add_test(test_core_quadrics)
qmp_add_test(test_core_curvature)
qmp_add_test(test_core_smoothing)
