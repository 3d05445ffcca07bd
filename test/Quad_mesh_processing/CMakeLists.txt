# Tests of Quad_mesh_processing. Assertions stay active: the tests are built
# optimized (-O2) but with NDEBUG undefined, so CGAL_precondition and assert work.
#
# Each topic owns a file `<topic>.cmake` in this directory that calls
# qmp_add_test(); they are all included below.

# qmp_add_test(<name> [SOURCES f.cpp ...] [ARGS ...] [LABELS ...] [DATA])
#   Registers a ctest <name> that runs the test program built from <name>.cpp
#   (or SOURCES) with ARGS, from this source directory. DATA: the test needs
#   CGAL's data set; it is passed as the environment variable QMP_CGAL_DATA_DIR
#   and the test is skipped at configure time when the data set is missing.
#   A second registration of the same source (e.g. a `long` variant with other
#   arguments) reuses its program instead of compiling it again.
#
# Compile time dominates the CI run (a CGAL-heavy translation unit costs
# 35-50 s of CPU, mostly template instantiation that every test of a topic
# repeats). With QMP_UNITY_TESTS (the default), the single-source tests of a
# suite are compiled as ONE translation unit: a generated driver includes the
# headers of all of them, then each source inside its own namespace with its
# `main` renamed, and dispatches on its first argument
# (`bin/test_suite_<suite> <test source stem> [args]`). A suite is a topic
# file, or the suite named by QMP_TEST_SUITE_OF_<topic> below. Test sources
# must therefore put all their #include lines at the top, at column 0, and
# declare nothing that must live at global scope.
# With -DQMP_UNITY_TESTS=OFF every source is its own program bin/<stem>
# (faster incremental builds while working on one test).
# `qmp_tests` builds every test program and qmp (used by the sanitizer build).
option(QMP_UNITY_TESTS "Compile the tests of one suite as one translation unit" ON)
# QMP_TESTS_SURFACE_MESH_ONLY: the tests instantiate and run on Surface_mesh only, not also on
# Polyhedron_3 (test_mesh_types.h). The sanitized build of scripts/test.sh uses it: fewer
# instantiations (the core suite: 205 s instead of 259 s of compile time at -O0 with ASan +
# UBSan) and shorter runs; the Release run covers Polyhedron_3.
# QMP_SANITIZE_SUITES: the suites a sanitized build (QMP_SANITIZE) builds and registers, or
# "all". scripts/test.sh (CI) sanitizes "core;operators;feature_curves" by default: the generic
# mesh code (validity, split, smoothing, statistics, every transactional operator) and the
# feature curves (whose largest clouds stay in the Release run) within the 30-minute budget; QMP_SANITIZE_SUITES=all scripts/test.sh sanitizes every suite (about 27 min more).
set(QMP_SANITIZE_SUITES "all" CACHE STRING "Test suites of a sanitized build (a list, or all)")
option(QMP_TESTS_SURFACE_MESH_ONLY "Run the tests on Surface_mesh only (not also on Polyhedron_3)" OFF)
set(QMP_TEST_SUITE_OF_refinement operators)
set(QMP_TEST_SUITE_OF_qms simplification)
set(QMP_TEST_SUITE_OF_qcoarsen simplification)
set(QMP_TEST_SUITE_OF_remesh simplification)

add_custom_target(qmp_tests)
if(TARGET qmp)
  add_dependencies(qmp_tests qmp)
endif()

function(qmp_configure_test_target target)
  target_link_libraries(${target} PRIVATE CGAL::Quad_mesh_processing)
  target_compile_options(${target} PRIVATE -UNDEBUG)
  if(QMP_TESTS_SURFACE_MESH_ONLY)
    target_compile_definitions(${target} PRIVATE QMP_TEST_SURFACE_MESH_ONLY)
  endif()
  if(QMP_SANITIZE)
    # a test may leave its largest inputs to the Release run (see test_feature_noise.cpp)
    target_compile_definitions(${target} PRIVATE QMP_TEST_SANITIZED)
  endif()
  add_dependencies(qmp_tests ${target})
  if(NOT QMP_SANITIZE)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O2>)
  endif()
endfunction()

function(qmp_add_test name)
  cmake_parse_arguments(T "DATA" "" "SOURCES;ARGS;LABELS" ${ARGN})
  if(T_DATA AND NOT QMP_CGAL_DATA_DIR)
    message(STATUS "Skipping ${name}: CGAL data set missing")
    return()
  endif()
  set(suite_of_test ${QMP_TEST_TOPIC})
  if(DEFINED QMP_TEST_SUITE_OF_${QMP_TEST_TOPIC})
    set(suite_of_test ${QMP_TEST_SUITE_OF_${QMP_TEST_TOPIC}})
  endif()
  if(QMP_SANITIZE AND NOT QMP_SANITIZE_SUITES STREQUAL "all" AND NOT suite_of_test IN_LIST QMP_SANITIZE_SUITES)
    return()
  endif()
  if(NOT T_SOURCES)
    set(T_SOURCES ${name}.cpp)
  endif()
  list(LENGTH T_SOURCES n_sources)
  if(QMP_UNITY_TESTS AND n_sources EQUAL 1)
    get_filename_component(unit ${T_SOURCES} NAME_WE)
    set(suite ${suite_of_test})
    set(target test_suite_${suite})
    get_property(units GLOBAL PROPERTY QMP_UNITS_${suite})
    if(NOT unit IN_LIST units)
      set_property(GLOBAL APPEND PROPERTY QMP_UNITS_${suite} ${unit})
      set_property(GLOBAL APPEND PROPERTY QMP_UNIT_SOURCES_${suite}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${T_SOURCES})
    endif()
    get_property(suites GLOBAL PROPERTY QMP_TEST_SUITES)
    if(NOT suite IN_LIST suites)
      set_property(GLOBAL APPEND PROPERTY QMP_TEST_SUITES ${suite})
    endif()
    set(command ${target} ${unit} ${T_ARGS})
  else()
    if(n_sources EQUAL 1)
      get_filename_component(target ${T_SOURCES} NAME_WE)
    else()
      set(target ${name})
    endif()
    if(NOT TARGET ${target})
      add_executable(${target} ${T_SOURCES})
      qmp_configure_test_target(${target})
    endif()
    set(command ${target} ${T_ARGS})
  endif()
  add_test(NAME ${name} COMMAND ${command}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set(labels ${T_LABELS})
  if(NOT labels)
    set(labels default)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
  set(env "QMP_CGAL_DATA_DIR=${QMP_CGAL_DATA_DIR}" "QMP_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}")
endfunction()

# Writes the driver of one suite and builds it (see QMP_UNITY_TESTS above).
function(qmp_add_test_suite suite)
  get_property(units GLOBAL PROPERTY QMP_UNITS_${suite})
  get_property(sources GLOBAL PROPERTY QMP_UNIT_SOURCES_${suite})
  set(includes "")
  foreach(src ${sources})
    file(STRINGS ${src} lines REGEX "^#include[ \t]*[<\"]")
    list(APPEND includes ${lines})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${src})
  endforeach()
  list(REMOVE_DUPLICATES includes)
  set(text "// Generated by test/Quad_mesh_processing/CMakeLists.txt: the tests of suite\n")
  string(APPEND text "// `${suite}` as one translation unit. Do not edit.\n")
  foreach(line ${includes})
    string(APPEND text "${line}\n")
  endforeach()
  string(APPEND text "#include <cstdio>\n#include <cstring>\n\n#define main qmp_unit_main\n")
  foreach(unit src IN ZIP_LISTS units sources)
    string(APPEND text "namespace qmp_unit_${unit} {\n#include \"${src}\"\n} // namespace qmp_unit_${unit}\n")
  endforeach()
  string(APPEND text "#undef main\n\n"
    "namespace {\n"
    "int qmp_call(int (*f)(), int, char**) { return f(); }\n"
    "int qmp_call(int (*f)(int, char**), int argc, char** argv) { return f(argc, argv); }\n"
    "}\n\n"
    "int main(int argc, char** argv)\n{\n"
    "  if(argc >= 2) {\n")
  foreach(unit ${units})
    string(APPEND text "    if(std::strcmp(argv[1], \"${unit}\") == 0)\n"
      "      return qmp_call(&qmp_unit_${unit}::qmp_unit_main, argc - 1, argv + 1);\n")
  endforeach()
  string(APPEND text "  }\n  std::fprintf(stderr, \"usage: %s TEST [args]; TEST is one of:")
  foreach(unit ${units})
    string(APPEND text " ${unit}")
  endforeach()
  string(APPEND text "\\n\", argv[0]);\n  return 2;\n}\n")
  set(driver ${CMAKE_CURRENT_BINARY_DIR}/unity/test_suite_${suite}.cpp)
  file(CONFIGURE OUTPUT ${driver} CONTENT "${text}" @ONLY)
  add_executable(test_suite_${suite} ${driver})
  target_include_directories(test_suite_${suite} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  qmp_configure_test_target(test_suite_${suite})
  # QMP_SANITIZE_FLAGS_<suite> (set in a topic file): compile options of the suite in the
  # sanitized build, after the build type's (e.g. -O1 for Eigen-heavy code that -O0 makes
  # 20 times slower)
  if(QMP_SANITIZE AND DEFINED QMP_SANITIZE_FLAGS_${suite})
    target_compile_options(test_suite_${suite} PRIVATE ${QMP_SANITIZE_FLAGS_${suite}})
  endif()
endfunction()

file(GLOB QMP_TEST_TOPICS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT QMP_TEST_TOPICS)
# QMP_RANDOM_ATTEMPTS: the randomized operator tests (random, qemerge, refine) make 20,000
# attempts in the Release run, half on each mesh type. The sanitized build of scripts/test.sh
# (-O0, ASan + UBSan, Surface_mesh only) runs them 25-40 times slower (test_operators_random:
# 284 s for 4,000 attempts): it makes 1,000, all on Surface_mesh.
if(QMP_SANITIZE)
  set(QMP_RANDOM_ATTEMPTS 1000)
else()
  set(QMP_RANDOM_ATTEMPTS 20000)
endif()
foreach(topic ${QMP_TEST_TOPICS})
  get_filename_component(QMP_TEST_TOPIC ${topic} NAME_WE)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${topic})
endforeach()
get_property(suites GLOBAL PROPERTY QMP_TEST_SUITES)
foreach(suite ${suites})
  qmp_add_test_suite(${suite})
endforeach()
