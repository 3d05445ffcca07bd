# Tests of Quad_mesh_processing. Assertions stay active: the tests are built
# optimized (-O2) but with NDEBUG undefined, so CGAL_precondition and assert work.
#
# Each topic owns a file `<topic>.cmake` in this directory that calls
# qmp_add_test(); they are all included below.

# qmp_add_test(<name> [SOURCES f.cpp ...] [ARGS ...] [LABELS ...] [DATA])
#   Builds <name>.cpp (or SOURCES) into bin/<program> and registers a ctest
#   running it from this source directory. DATA: the test needs CGAL's data
#   set; it is passed as the environment variable QMP_CGAL_DATA_DIR and the
#   test is skipped at configure time when the data set is missing.
# `qmp_tests` builds every test program and qmp (used by the sanitizer build).
add_custom_target(qmp_tests)
if(TARGET qmp)
  add_dependencies(qmp_tests qmp)
endif()

function(qmp_add_test name)
  cmake_parse_arguments(T "DATA" "" "SOURCES;ARGS;LABELS" ${ARGN})
  if(T_DATA AND NOT QMP_CGAL_DATA_DIR)
    message(STATUS "Skipping ${name}: CGAL data set missing")
    return()
  endif()
  if(NOT T_SOURCES)
    set(T_SOURCES ${name}.cpp)
  endif()
  # One program per source file: a second registration of the same file (e.g. a
  # `long` variant with other arguments) reuses the program instead of compiling it again.
  list(LENGTH T_SOURCES n_sources)
  if(n_sources EQUAL 1)
    get_filename_component(target ${T_SOURCES} NAME_WE)
  else()
    set(target ${name})
  endif()
  if(NOT TARGET ${target})
    add_executable(${target} ${T_SOURCES})
    target_link_libraries(${target} PRIVATE CGAL::Quad_mesh_processing)
    target_compile_options(${target} PRIVATE -UNDEBUG)
    add_dependencies(qmp_tests ${target})
    if(NOT QMP_SANITIZE)
      target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O2>)
    endif()
  endif()
  add_test(NAME ${name} COMMAND ${target} ${T_ARGS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set(labels ${T_LABELS})
  if(NOT labels)
    set(labels default)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
  set(env "QMP_CGAL_DATA_DIR=${QMP_CGAL_DATA_DIR}" "QMP_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}")
endfunction()

file(GLOB QMP_TEST_TOPICS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT QMP_TEST_TOPICS)
foreach(topic ${QMP_TEST_TOPICS})
  include(${CMAKE_CURRENT_SOURCE_DIR}/${topic})
endforeach()
