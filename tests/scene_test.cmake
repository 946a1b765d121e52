# A scene test (cmake -P script; tests/CMakeLists.txt adds one for each
# tests/NAME.prm and NAME.mpirun=N.output): runs sarcomere on SCENE in the
# fresh directory DIR (under MPIEXEC, if given), keeps its screen output in
# DIR/output, and compares the physical columns of DIR/results/statistics.csv
# with EXPECTED (tests/compare_statistics.py).
# Arguments: -DSARCOMERE= -DSCENE= -DEXPECTED= -DDIR= -DPYTHON= and, for a run
# on several ranks, -DMPIEXEC= with the launcher and its arguments separated
# by '|'.
cmake_minimum_required(VERSION 3.13.4)

file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
string(REPLACE "|" ";" launcher "${MPIEXEC}")
execute_process(COMMAND ${launcher} ${SARCOMERE} ${SCENE}
                        --set "Output/Directory=results"
                WORKING_DIRECTORY ${DIR} RESULT_VARIABLE result
                OUTPUT_VARIABLE output ERROR_VARIABLE output)
file(WRITE ${DIR}/output "${output}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "sarcomere failed (${result}) on ${SCENE}:\n${output}")
endif()

execute_process(COMMAND ${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/compare_statistics.py
                        ${DIR}/results/statistics.csv ${EXPECTED}
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${DIR}/results/statistics.csv differs from "
                      "${EXPECTED} (screen output: ${DIR}/output)")
endif()
