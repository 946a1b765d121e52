# sarcomere: active contraction of heart muscle on deal.II 9.4.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT DEAL_II_WITH_TRILINOS OR NOT DEAL_II_TRILINOS_WITH_SACADO)
  message(FATAL_ERROR "sarcomere needs deal.II with Trilinos/Sacado (automatic differentiation).")
endif()
if(NOT DEAL_II_WITH_SUNDIALS OR NOT DEAL_II_WITH_UMFPACK)
  message(FATAL_ERROR "sarcomere needs deal.II with SUNDIALS (KINSOL) and UMFPACK.")
endif()
# HDF5 reads the heavy data of .xdmf meshes and fields, zlib the compressed
# binary arrays of .vtu files (doc/inputs.md).
set(_missing)
foreach(_feature HDF5 ZLIB)
  if(NOT DEAL_II_WITH_${_feature})
    list(APPEND _missing "DEAL_II_WITH_${_feature}")
  endif()
endforeach()
if(_missing)
  string(REPLACE ";" " and " _missing "${_missing}")
  message(FATAL_ERROR "sarcomere needs deal.II with HDF5 (.xdmf files) and "
          "zlib (compressed .vtu files), but the deal.II in ${deal.II_DIR} "
          "was built without ${_missing}.")
endif()

# Release unless asked otherwise (deal.II's own default would be Debug).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()

deal_ii_initialize_cached_variables()
project(sarcomere VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

# ccache caches translation units that use a precompiled header only when
# told to be sloppy about #defines and time macros (ccache(1),
# "Precompiled headers").
# A launcher given on the command line wins.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros ${CCACHE_PROGRAM})
endif()
include(cmake/precompiled_headers.cmake)

file(GLOB_RECURSE SARCOMERE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM SARCOMERE_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)

# The library, installed as libsarcomere_lib and exported as
# sarcomere::sarcomere (cmake/sarcomereConfig.cmake.in).
add_library(sarcomere_lib SHARED ${SARCOMERE_SOURCES})
target_compile_definitions(sarcomere_lib PRIVATE
                           SARCOMERE_VERSION="${PROJECT_VERSION}")
# A unity build compiles the sources in batches of eight, each batch one
# translation unit: half the fresh build time, at the price of rebuilding
# the batch of an edited source. -DSARCOMERE_UNITY_BUILD=OFF compiles each
# source on its own (scripts/check_debug.sh does, so that a source that
# misses an include is found). linear_solver.cc stays out: a Trilinos header
# it includes says "using namespace Teuchos", whose Utilities then clash with
# deal.II's in the sources after it.
option(SARCOMERE_UNITY_BUILD "Compile the library's sources in batches" ON)
set_target_properties(sarcomere_lib PROPERTIES
  UNITY_BUILD ${SARCOMERE_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)
set_source_files_properties(${CMAKE_SOURCE_DIR}/source/solver/linear_solver.cc
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(sarcomere_lib PROPERTIES EXPORT_NAME sarcomere)
target_include_directories(sarcomere_lib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(sarcomere_lib PRIVATE -Wall -Wextra)
sarcomere_setup_target(sarcomere_lib)
# deal_ii_setup_target makes deal.II's flags and definitions (of this build
# type) public; a program that uses the installed library sets its own with
# deal_ii_setup_target, so they stay inside this build tree. The link to
# deal.II's library target stays in the exported interface.
foreach(_property INTERFACE_COMPILE_OPTIONS INTERFACE_COMPILE_DEFINITIONS)
  get_target_property(_value sarcomere_lib ${_property})
  if(_value)
    set_target_properties(sarcomere_lib PROPERTIES
      ${_property} "$<BUILD_INTERFACE:${_value}>")
  endif()
endforeach()

add_executable(sarcomere ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(sarcomere sarcomere_lib)
target_compile_options(sarcomere PRIVATE -Wall -Wextra)
target_compile_definitions(sarcomere PRIVATE
                           SARCOMERE_VERSION="${PROJECT_VERSION}")
sarcomere_setup_target(sarcomere)

# The parameter reference, regenerated with every build of the executable;
# the test parameter_reference checks that doc/parameters.md matches it.
add_custom_command(TARGET sarcomere POST_BUILD
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/make_parameter_reference.sh
          $<TARGET_FILE:sarcomere> ${CMAKE_BINARY_DIR}/parameters.md
  COMMENT "Writing the parameter reference")

# Installation: library, headers, executable and the CMake package, so that
# another deal.II program can use find_package(sarcomere) (README, "Using the
# law in your own program"; examples/bcs_at_a_point). The installed
# executable finds the library relative to itself; libraries found outside
# the build tree (deal.II in a non-system prefix) stay in the RPATH.
file(RELATIVE_PATH _lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(sarcomere PROPERTIES
  INSTALL_RPATH "$ORIGIN/${_lib_from_bin}" INSTALL_RPATH_USE_LINK_PATH ON)
set_target_properties(sarcomere_lib PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS sarcomere_lib EXPORT sarcomereTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS sarcomere RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/sarcomere
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
# The scenes with the meshes they name (../meshes from prm/), the docs and
# the plot script under share/sarcomere: an installed sarcomere runs
# share/sarcomere/prm/*.prm as the source tree does.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/prm ${CMAKE_SOURCE_DIR}/meshes
                  ${CMAKE_SOURCE_DIR}/doc
        DESTINATION ${CMAKE_INSTALL_DATADIR}/sarcomere)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/LICENSE
              ${CMAKE_SOURCE_DIR}/CITATION.cff
        DESTINATION ${CMAKE_INSTALL_DATADIR}/sarcomere)
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/plot_statistics.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/sarcomere/scripts)

set(SARCOMERE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sarcomere)
install(EXPORT sarcomereTargets NAMESPACE sarcomere::
        DESTINATION ${SARCOMERE_CMAKE_DIR})
include(CMakePackageConfigHelpers)
# The deal.II the library was built with: the package asks for the same one.
set(SARCOMERE_DEAL_II_DIR ${deal.II_DIR})
set(SARCOMERE_DEAL_II_VERSION ${DEAL_II_PACKAGE_VERSION})
set(SARCOMERE_BUILD_TYPE ${CMAKE_BUILD_TYPE})
configure_package_config_file(
  ${CMAKE_SOURCE_DIR}/cmake/sarcomereConfig.cmake.in
  ${CMAKE_BINARY_DIR}/sarcomereConfig.cmake
  INSTALL_DESTINATION ${SARCOMERE_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
# 0.y: a new minor version may change the interface.
write_basic_package_version_file(
  ${CMAKE_BINARY_DIR}/sarcomereConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/sarcomereConfig.cmake
              ${CMAKE_BINARY_DIR}/sarcomereConfigVersion.cmake
        DESTINATION ${SARCOMERE_CMAKE_DIR})

enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)

# The header check: one translation unit per header of include/sarcomere
# that includes it twice (the include guard) and nothing else, without the
# precompiled header and unoptimised, so that a header that misses an include
# fails to compile. Not built by default: scripts/check_headers.sh builds it
# (cmake/check_headers.cmake), as CI does.
file(GLOB_RECURSE SARCOMERE_HEADERS CONFIGURE_DEPENDS
     RELATIVE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/include/sarcomere/*.h)
set(_header_sources)
foreach(_header ${SARCOMERE_HEADERS})
  string(REGEX REPLACE "[/.]" "_" _name ${_header})
  set(_source ${CMAKE_BINARY_DIR}/installed_headers/${_name}.cc)
  # Written once: a new time stamp would rebuild it.
  if(NOT EXISTS ${_source})
    file(WRITE ${_source} "#include <${_header}>\n#include <${_header}>\n")
  endif()
  list(APPEND _header_sources ${_source})
endforeach()
add_library(installed_headers OBJECT EXCLUDE_FROM_ALL ${_header_sources})
target_include_directories(installed_headers PRIVATE ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(installed_headers)
target_compile_definitions(installed_headers PRIVATE OMPI_SKIP_MPICXX
                                                     MPICH_SKIP_MPICXX)
target_compile_options(installed_headers PRIVATE -O0 -g0)

# The installed package: examples/bcs_at_a_point built against a fresh
# install and its output compared (tests/install_package.cmake).
add_test(NAME install_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -DNUMDIFF=${NUMDIFF_EXECUTABLE}
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                 -P ${CMAKE_SOURCE_DIR}/tests/install_package.cmake)
set_tests_properties(install_package PROPERTIES TIMEOUT 900)

# scripts/plot_statistics.py on a run of the cube twitch, with Debian's
# python3 (which has matplotlib).
add_test(NAME plot_statistics
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DSARCOMERE=$<TARGET_FILE:sarcomere> -DPYTHON=/usr/bin/python3
                 -P ${CMAKE_SOURCE_DIR}/tests/plot_statistics.cmake)
set_tests_properties(plot_statistics PROPERTIES TIMEOUT 600)
