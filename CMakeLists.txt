# ICS: plans and exactly certifies three-disc cages of convex polygons.
cmake_minimum_required(VERSION 3.16)
project(ics VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(ICS_BUILD_TESTS "Build the Catch2 tests" ON)
option(ICS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ICS_BUILD_APPS "Build the ics tool" ON)
option(ICS_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra)
# The libraries are static and also linked into the Python module (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(ICS_BUILD_TESTS)
  # Before any find_package(CGAL): CGAL's CMake files declare BUILD_TESTING with default OFF,
  # which would make include(CTest) skip enable_testing() on a fresh configure.
  set(BUILD_TESTING ON CACHE BOOL "Build the tests" FORCE)
  include(CTest)
  enable_testing()
endif()

add_subdirectory(kernel)
add_subdirectory(io)
add_subdirectory(planner)
add_subdirectory(certify)
add_subdirectory(pipeline)
add_subdirectory(view)
add_subdirectory(figures)
add_subdirectory(bench)
option(ICS_BUILD_PYTHON "Build the Python module when pybind11 is present" ON)
if(ICS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ICS_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(ICS_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(ICS_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()
if(ICS_BUILD_BENCHMARKS AND ICS_BUILD_TESTS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

# `cmake --install build --prefix P`: the libraries, their public headers, the tool, and a CMake
# package (find_package(ics) gives ics::kernel, ics::io, ics::planner, ics::certify, ics::pipeline,
# ics::view, ics::figures).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ics_kernel ics_io ics_planner ics_certify ics_pipeline ics_view ics_figures EXPORT icsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(module kernel io planner certify pipeline view figures)
  install(DIRECTORY ${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
if(ICS_BUILD_APPS)
  install(TARGETS ics RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT icsTargets NAMESPACE ics:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ics)
configure_package_config_file(cmake/icsConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/icsConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ics)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/icsConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/icsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/icsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ics)
