# Benchmarks (never run as tests with time limits). Each topic owns a file
# `<topic>.cmake` here that calls qmp_add_benchmark().
function(qmp_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES" ${ARGN})
  if(NOT B_SOURCES)
    set(B_SOURCES ${name}.cpp)
  endif()
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE CGAL::Quad_mesh_processing)
  target_compile_definitions(${name} PRIVATE "QMP_CGAL_DATA_DIR=\"${QMP_CGAL_DATA_DIR}\"")
endfunction()

file(GLOB QMP_BENCH_TOPICS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT QMP_BENCH_TOPICS)
foreach(topic ${QMP_BENCH_TOPICS})
  include(${topic})
endforeach()
