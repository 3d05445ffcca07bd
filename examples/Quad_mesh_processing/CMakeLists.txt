# Examples (short CGAL-style tutorial programs) and the qmp command-line tool.

# qmp_add_example(<name>): builds <name>.cpp into bin/<name>.
function(qmp_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Quad_mesh_processing)
endfunction()

qmp_add_example(quad_mesh_statistics_example)
qmp_add_example(linear_quad_split_example)
qmp_add_example(feature_curves_example)
qmp_add_example(quad_operators_example)

# qmp: every qmp/cmd_*.cpp registers one subcommand.
file(GLOB QMP_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/qmp/cmd_*.cpp)
list(SORT QMP_COMMAND_SOURCES)
add_executable(qmp qmp/main.cpp qmp/qmp_features.cpp ${QMP_COMMAND_SOURCES})
# One translation unit: the commands instantiate the same mesh, IO and
# package templates, and compiled apart they cost 2-3 times the CPU time of
# the unity build (each command file keeps its own named namespace).
set_target_properties(qmp PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(qmp PRIVATE CGAL::Quad_mesh_processing)
target_include_directories(qmp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/qmp)
if(QMP_CGAL_DATA_DIR)
  target_compile_definitions(qmp PRIVATE "QMP_DEFAULT_DATA_DIR=\"${QMP_CGAL_DATA_DIR}\"")
endif()
