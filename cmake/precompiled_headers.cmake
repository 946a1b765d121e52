# How every target of this project is compiled: sarcomere_setup_target(T)
# is deal_ii_setup_target(T) and the three things below, which make a
# translation unit three times faster to compile (doc/testing.md, "Build
# time").
# - Every translation unit of deal.II 9.4 parses about 200,000 lines before
#   its first own line (deal.II's config.h brings MPI's C++ bindings, ADOL-C
#   and Sacado). The target sarcomere_pch parses those and the deal.II
#   headers most of our sources need once, into a precompiled header that
#   every target reuses. It holds third-party headers only: editing one of
#   ours does not rebuild it, and the header check (installed_headers) does
#   not use it. -DSARCOMERE_PRECOMPILED_HEADERS=OFF turns it off.
# - OpenMPI's C++ bindings, which nothing here uses, are skipped: with them
#   every translation unit generates their virtual functions.
# - A Release build carries no debugging information (deal.II's Release
#   flags ask for it: a third of the time of a translation unit).
option(SARCOMERE_PRECOMPILED_HEADERS
       "Parse deal.II's headers once, into a precompiled header" ON)

function(sarcomere_setup_target _target)
  deal_ii_setup_target(${_target})
  sarcomere_compile_options(${_target})
endfunction()

# The three things above, for a target that has had deal_ii_setup_target
# (the test programs of deal_ii_pickup_tests).
function(sarcomere_compile_options _target)
  # OpenMPI's switch (MPICH's has another name).
  target_compile_definitions(${_target} PRIVATE OMPI_SKIP_MPICXX
                                                MPICH_SKIP_MPICXX)
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    # After deal.II's -g, which deal_ii_setup_target has set.
    target_compile_options(${_target} PRIVATE -g0)
  endif()
  if(SARCOMERE_PRECOMPILED_HEADERS AND NOT _target STREQUAL "sarcomere_pch")
    target_precompile_headers(${_target} REUSE_FROM sarcomere_pch)
  endif()
endfunction()

if(SARCOMERE_PRECOMPILED_HEADERS)
  set(_headers
    base/conditional_ostream.h base/exceptions.h base/function_parser.h
    base/logstream.h base/mpi.h base/parameter_handler.h base/point.h
    base/quadrature_lib.h base/symmetric_tensor.h base/tensor.h base/timer.h
    base/utilities.h fe/fe_values.h grid/tria.h lac/full_matrix.h
    lac/vector.h)
  set(_includes)
  foreach(_header ${_headers})
    list(APPEND _includes <deal.II/${_header}>)
  endforeach()
  list(APPEND _includes <Sacado_Fad_SFad.hpp>)

  # A target needs a source; the precompiled header is its product.
  # Written once: a new time stamp would rebuild it.
  set(_source ${CMAKE_BINARY_DIR}/sarcomere_pch.cc)
  if(NOT EXISTS ${_source})
    file(WRITE ${_source} "// The precompiled header of target sarcomere_pch.\n")
  endif()
  add_library(sarcomere_pch OBJECT ${_source})
  # Position-independent, as the library is, so that every target may reuse
  # it.
  set_target_properties(sarcomere_pch PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_precompile_headers(sarcomere_pch PRIVATE ${_includes})
  sarcomere_setup_target(sarcomere_pch)
endif()
