# Tests of the quad-mesh core (package foundation).
qmp_add_test(test_core_generators)
qmp_add_test(test_core_statistics)
qmp_add_test(test_core_data DATA)
# the command-line tests need the qmp program (not built by the sanitized build of scripts/test.sh)
if(TARGET qmp)
  qmp_add_test(test_qmp_cli DATA)
endif()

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

# The tutorial programs check what they print (validity after every step) and
# exit non-zero on failure: run them (Release build only; the sanitizer build
# compiles the tests and qmp, not the examples).
foreach(example quad_mesh_statistics_example linear_quad_split_example quad_operators_example)
  if(TARGET ${example} AND NOT QMP_SANITIZE)
    add_test(NAME ${example} COMMAND ${example} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(${example} PROPERTIES LABELS "default;no_sanitizer"
                         ENVIRONMENT "QMP_CGAL_DATA_DIR=${QMP_CGAL_DATA_DIR}")
  endif()
endforeach()
