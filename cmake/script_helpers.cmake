# Helpers of the cmake -P scripts (tests/install_package.cmake,
# cmake/check_headers.cmake): include(.../cmake/script_helpers.cmake).

# run(<command> [args...]): fails the script unless the command exits with
# 0; its standard output and error are in `output` afterwards.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result
                  OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${result}): ${command}\n${output}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()
