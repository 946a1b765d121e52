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

# doc/parameters.md must be the reference the build writes.
add_test(NAME parameter_reference
         COMMAND ${CMAKE_COMMAND} -E compare_files
                 ${CMAKE_BINARY_DIR}/parameters.md ${CMAKE_SOURCE_DIR}/doc/parameters.md)
