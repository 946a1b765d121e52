# deal.II-style diff tests: NAME.cc or NAME.prm next to NAME.output.
set(TEST_LIBRARIES sarcomere_lib)
set(TEST_TARGET sarcomere)
set(TEST_TIME_LIMIT 900)
include_directories(${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
add_compile_definitions(SARCOMERE_EXECUTABLE="$<TARGET_FILE:sarcomere>"
                        SARCOMERE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# NAME.mpirun=2.output runs NAME under mpirun; a 2-core machine needs
# --oversubscribe for more ranks than free cores.
set(DEAL_II_MPIEXEC_PREFLAGS ${DEAL_II_MPIEXEC_PREFLAGS} --oversubscribe)
deal_ii_pickup_tests()
string(TOLOWER ${CMAKE_BUILD_TYPE} _build)

# The test programs are compiled as the library is (deal_ii_pickup_tests has
# called deal_ii_setup_target).
get_property(_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(_target ${_targets})
  get_target_property(_type ${_target} TYPE)
  if(_type STREQUAL "EXECUTABLE")
    sarcomere_compile_options(${_target})
    # The guard file deal.II adds to each test program is empty: no
    # precompiled header to load for it.
    get_target_property(_sources ${_target} SOURCES)
    foreach(_source ${_sources})
      if(_source MATCHES "interrupt_guard.cc$")
        set_source_files_properties(${_source} PROPERTIES
                                    SKIP_PRECOMPILE_HEADERS ON)
      endif()
    endforeach()
  endif()
endforeach()

# A process that starts MPI on its own (every test program and most runs of
# sarcomere in the tests) takes 0.4 s in OpenMPI's start-up unless told that
# it is alone and that shared memory is all it needs; the tests start about
# 300 such processes. mpirun's runs use the same transport, and their ranks
# yield the core while they wait (ctest runs two tests at once on two cores:
# a rank that spins would take the other test's core).
get_property(_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_tests} PROPERTIES ENVIRONMENT
  "OMPI_MCA_ess_singleton_isolated=1;OMPI_MCA_pml=ob1;OMPI_MCA_btl=self,vader;OMPI_MCA_mpi_yield_when_idle=1")
# The longest tests first (ctest's cost estimates of a fresh build are all
# equal), so that the others fill the second core.
foreach(_long mpi_serial_equals_parallel restart heartbeat_phases input_guards
              bad_input)
  set_tests_properties(tests/${_long}.${_build} PROPERTIES COST 100)
endforeach()

# doc/parameters.md must be the reference the build writes.
add_test(NAME parameter_reference
         COMMAND ${CMAKE_COMMAND} -E compare_files
                 ${CMAKE_BINARY_DIR}/parameters.md ${CMAKE_SOURCE_DIR}/doc/parameters.md)
