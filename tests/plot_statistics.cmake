# scripts/plot_statistics.py on a real run (cmake -P script, run by the test
# plot_statistics): the isometric cube twitch runs into a fresh folder, then
# 1. --list shows every statistics.csv column with the unit the run wrote to
#    statistics_columns.csv;
# 2. a plot of two columns writes a PNG (its signature and a size checked);
# 3. an unknown column and a unit that does not fit the column each fail
#    with a message naming them, and write nothing.
# Arguments: -DSOURCE_DIR= -DBUILD_DIR= -DSARCOMERE= -DPYTHON=
cmake_minimum_required(VERSION 3.13.4)

set(dir ${BUILD_DIR}/plot-statistics-test)
set(plot ${PYTHON} ${SOURCE_DIR}/scripts/plot_statistics.py)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})

function(run expect_success)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result
                  OUTPUT_VARIABLE output ERROR_VARIABLE output
                  WORKING_DIRECTORY ${dir})
  string(REPLACE ";" " " command "${ARGN}")
  if(expect_success AND NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${command}\n${output}")
  elseif(NOT expect_success AND result EQUAL 0)
    message(FATAL_ERROR "succeeded, but should fail: ${command}\n${output}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

function(require_contains text part what)
  string(FIND "${text}" "${part}" position)
  if(position EQUAL -1)
    message(FATAL_ERROR "${what}: '${part}' not found in\n${text}")
  endif()
endfunction()

run(TRUE ${SARCOMERE} ${SOURCE_DIR}/prm/cube_isometric.prm --quiet
    --set "Output/Directory=${dir}/run")
set(csv ${dir}/run/statistics.csv)

# 1. The columns with their units (the scene is in SI units).
run(TRUE ${plot} ${csv} --list)
require_contains("${output}" "time [s]" "--list")
require_contains("${output}" "mean_active_stress [Pa]" "--list")

# 2. A picture.
run(TRUE ${plot} ${csv} ${dir}/stress.png
    --columns mean_active_stress,max_active_stress)
file(READ ${dir}/stress.png signature LIMIT 8 HEX)
file(SIZE ${dir}/stress.png size)
if(NOT signature STREQUAL "89504e470d0a1a0a" OR size LESS 10000)
  message(FATAL_ERROR "stress.png is not a PNG of a plot "
                      "(signature ${signature}, ${size} bytes)")
endif()

# 3. Errors name what is wrong and write no picture.
run(FALSE ${plot} ${csv} ${dir}/bad.png --columns no_such_column)
require_contains("${output}" "no_such_column" "an unknown column")
run(FALSE ${plot} ${csv} ${dir}/bad.png --columns time --scale time=mL)
require_contains("${output}" "time" "a unit that does not fit")
if(EXISTS ${dir}/bad.png)
  message(FATAL_ERROR "a failed plot wrote ${dir}/bad.png")
endif()
message(STATUS "plot_statistics.py: --list with units, a PNG, two errors")
