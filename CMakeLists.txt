# Quad_mesh_processing: header-only CGAL package.
cmake_minimum_required(VERSION 3.16...3.25)
project(Quad_mesh_processing VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(QMP_BUILD_EXAMPLES   "Build the examples and the qmp tool" ON)
option(QMP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(QMP_SANITIZE         "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
include(CTest) # defines BUILD_TESTING (default ON)

find_program(QMP_CCACHE ccache)
if(QMP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${QMP_CCACHE}")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 QUIET)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Quad_mesh_processing needs Eigen 3 (Debian: libeigen3-dev)")
endif()
find_package(TBB QUIET)
include(CGAL_TBB_support)

# ---------------------------------------------------------------- the package
add_library(Quad_mesh_processing INTERFACE)
add_library(CGAL::Quad_mesh_processing ALIAS Quad_mesh_processing)
target_include_directories(Quad_mesh_processing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Quad_mesh_processing INTERFACE cxx_std_17)
target_link_libraries(Quad_mesh_processing INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Quad_mesh_processing INTERFACE CGAL::TBB_support)
endif()

# Every executable goes to <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(QMP_SANITIZE)
  set(QMP_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${QMP_SANITIZER_FLAGS})
  add_link_options(${QMP_SANITIZER_FLAGS})
endif()

# ------------------------------------------------------ CGAL's data set
# Unpacked from the Debian package libcgal-demo into the build tree.
set(QMP_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data set archive (Debian package libcgal-demo)")
set(QMP_CGAL_DATA_DIR "" CACHE PATH "Directory holding CGAL's data set (meshes/, points_3/, ...)")
if(NOT QMP_CGAL_DATA_DIR AND EXISTS "${QMP_CGAL_DATA_ARCHIVE}")
  set(_qmp_unpacked "${CMAKE_BINARY_DIR}/cgal-data")
  if(NOT EXISTS "${_qmp_unpacked}/data/meshes/fandisk.off")
    message(STATUS "Unpacking CGAL's data set into ${_qmp_unpacked}")
    file(MAKE_DIRECTORY "${_qmp_unpacked}")
    file(ARCHIVE_EXTRACT INPUT "${QMP_CGAL_DATA_ARCHIVE}" DESTINATION "${_qmp_unpacked}"
         PATTERNS "data/meshes/*" "data/points_3/*")
  endif()
  set(QMP_CGAL_DATA_DIR "${_qmp_unpacked}/data" CACHE PATH
      "Directory holding CGAL's data set (meshes/, points_3/, ...)" FORCE)
endif()
if(QMP_CGAL_DATA_DIR)
  message(STATUS "CGAL data set: ${QMP_CGAL_DATA_DIR}")
else()
  message(STATUS "CGAL data set not found (install libcgal-demo); data-driven tests are skipped")
endif()

if(QMP_BUILD_EXAMPLES)
  add_subdirectory(examples/Quad_mesh_processing)
endif()
if(BUILD_TESTING)
  add_subdirectory(test/Quad_mesh_processing)
endif()
if(QMP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Quad_mesh_processing)
endif()

# ------------------------------------------------------------- installation
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Quad_mesh_processing EXPORT Quad_mesh_processingTargets)
set(QMP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Quad_mesh_processing)
install(EXPORT Quad_mesh_processingTargets NAMESPACE CGAL:: DESTINATION ${QMP_CMAKE_DIR})
configure_package_config_file(cmake/Quad_mesh_processingConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Quad_mesh_processingConfig.cmake
  INSTALL_DESTINATION ${QMP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Quad_mesh_processingConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Quad_mesh_processingConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Quad_mesh_processingConfigVersion.cmake
        DESTINATION ${QMP_CMAKE_DIR})
if(QMP_BUILD_EXAMPLES)
  install(TARGETS qmp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
