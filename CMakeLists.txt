# sarcomere: active contraction of heart muscle on deal.II 9.4.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT DEAL_II_WITH_TRILINOS OR NOT DEAL_II_TRILINOS_WITH_SACADO)
  message(FATAL_ERROR "sarcomere needs deal.II with Trilinos/Sacado (automatic differentiation).")
endif()
if(NOT DEAL_II_WITH_SUNDIALS OR NOT DEAL_II_WITH_UMFPACK)
  message(FATAL_ERROR "sarcomere needs deal.II with SUNDIALS (KINSOL) and UMFPACK.")
endif()

# Release unless asked otherwise (deal.II's own default would be Debug).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()

deal_ii_initialize_cached_variables()
project(sarcomere CXX)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

file(GLOB_RECURSE SARCOMERE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM SARCOMERE_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)

add_library(sarcomere_lib SHARED ${SARCOMERE_SOURCES})
target_include_directories(sarcomere_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_options(sarcomere_lib PRIVATE -Wall -Wextra)
deal_ii_setup_target(sarcomere_lib)

add_executable(sarcomere ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(sarcomere sarcomere_lib)
target_compile_options(sarcomere PRIVATE -Wall -Wextra)
deal_ii_setup_target(sarcomere)

# The parameter reference, regenerated with every build of the executable;
# the test parameter_reference checks that doc/parameters.md matches it.
add_custom_command(TARGET sarcomere POST_BUILD
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/make_parameter_reference.sh
          $<TARGET_FILE:sarcomere> ${CMAKE_BINARY_DIR}/parameters.md
  COMMENT "Writing the parameter reference")

enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)
