# The installed package as another program sees it (cmake -P script, run by
# the test install_package):
# 1. installs the build tree BUILD_DIR into the fresh prefix
#    BUILD_DIR/install-test and checks that the installed sarcomere runs
#    with the installed library, and an installed scene with the installed
#    mesh it names (share/sarcomere: scenes, meshes, docs, plot script);
# 2. configures and builds examples/bcs_at_a_point in a fresh directory
#    against that prefix only (no package registry, not the source tree's
#    include directory: checked in the compile commands);
# 3. runs it and compares its output with
#    examples/bcs_at_a_point/bcs_at_a_point.output by numdiff.
# Any failing step fails the test.
# Arguments: -DSOURCE_DIR= -DBUILD_DIR= -DBUILD_TYPE= -DNUMDIFF= and
# -DLIBDIR= (lib, or lib/<multiarch> for the prefix /usr).
cmake_minimum_required(VERSION 3.13.4)

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/script_helpers.cmake)

# Fails unless `text` contains the string `part` (no regular expression:
# paths may hold '+' or '.').
function(require_contains text part what)
  string(FIND "${text}" "${part}" position)
  if(position EQUAL -1)
    message(FATAL_ERROR "${what}: '${part}' not found in\n${text}")
  endif()
endfunction()

# Fails unless `binary` loads the library of the prefix (ldd, symbolic links
# and '..' resolved).
function(require_prefix_library binary)
  run(ldd ${binary})
  string(REGEX MATCH "libsarcomere_lib.so => ([^ \t\n]+)" match "${output}")
  get_filename_component(loaded "${CMAKE_MATCH_1}" REALPATH)
  get_filename_component(expected ${prefix}/${LIBDIR}/libsarcomere_lib.so REALPATH)
  if(NOT match OR NOT loaded STREQUAL expected)
    message(FATAL_ERROR "${binary} does not load ${expected}:\n${output}")
  endif()
endfunction()

set(prefix ${BUILD_DIR}/install-test)
set(example_build ${BUILD_DIR}/install-test-example)
set(example ${SOURCE_DIR}/examples/bcs_at_a_point)

# 1. Install into a fresh prefix.
file(REMOVE_RECURSE ${prefix} ${example_build})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(file bin/sarcomere include/sarcomere/active_laws/bcs_law.h
             share/sarcomere/prm/default.prm share/sarcomere/doc/parameters.md
             share/sarcomere/meshes/arostica2025/ellipsoid_0.005.xdmf
             share/sarcomere/scripts/plot_statistics.py
             share/sarcomere/LICENSE
             ${LIBDIR}/cmake/sarcomere/sarcomereConfig.cmake
             ${LIBDIR}/cmake/sarcomere/sarcomereConfigVersion.cmake
             ${LIBDIR}/cmake/sarcomere/sarcomereTargets.cmake)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif()
endforeach()
# The installed executable loads the installed library (its RPATH).
require_prefix_library(${prefix}/bin/sarcomere)
# It runs, with the laws of the installed library registered.
run(${prefix}/bin/sarcomere --print-parameters)
require_contains("${output}" "set Passive law" "bin/sarcomere --print-parameters")
require_contains("${output}" "subsection BCS" "bin/sarcomere --print-parameters")
# An installed scene finds the installed mesh it names (../meshes).
run(${prefix}/bin/sarcomere
    ${prefix}/share/sarcomere/prm/arostica2025_step1_official_mesh.prm
    --quiet --set "Time/End time=1e-9"
    --set "Output/Directory=${BUILD_DIR}/install-test-run")
# The cavity of the official mesh, 167.5 mL: the mesh was read.
require_contains("${output}" "lv volume: 0.0001675"
                 "the installed arostica2025_step1_official_mesh.prm")
message(STATUS "installed into ${prefix}; bin/sarcomere loads "
               "${LIBDIR}/libsarcomere_lib.so")

# 2. Configure and build the example against the prefix only.
run(${CMAKE_COMMAND} -S ${example} -B ${example_build}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
run(${CMAKE_COMMAND} --build ${example_build})
file(STRINGS ${example_build}/CMakeCache.txt package_dir
     REGEX "^sarcomere_DIR:")
require_contains("${package_dir}" "=${prefix}/${LIBDIR}/cmake/sarcomere"
                 "the package found")
# The headers come from the prefix (an imported target's include directory
# is a system one), never from the source tree.
file(READ ${example_build}/compile_commands.json commands)
require_contains("${commands}" "-isystem ${prefix}/include "
                 "the example's compile command")
string(FIND "${commands}" "${SOURCE_DIR}/include" position)
if(NOT position EQUAL -1)
  message(FATAL_ERROR "the example was compiled with the source tree's "
                      "headers:\n${commands}")
endif()
require_prefix_library(${example_build}/bcs_at_a_point)
message(STATUS "example compiled with -isystem ${prefix}/include, "
               "loads ${prefix}/${LIBDIR}/libsarcomere_lib.so")

# 3. Run it and compare with the expected output.
run(${example_build}/bcs_at_a_point)
file(WRITE ${example_build}/bcs_at_a_point.txt "${output}")
execute_process(COMMAND ${NUMDIFF} -q -a 1e-6 -r 1e-8 -s " \t\n=,:;<>[]()"
                        ${example_build}/bcs_at_a_point.txt
                        ${example}/bcs_at_a_point.output
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  execute_process(COMMAND ${NUMDIFF} -a 1e-6 -r 1e-8 -s " \t\n=,:;<>[]()"
                          ${example_build}/bcs_at_a_point.txt
                          ${example}/bcs_at_a_point.output)
  message(FATAL_ERROR "bcs_at_a_point: output differs from "
                      "${example}/bcs_at_a_point.output")
endif()
message(STATUS "bcs_at_a_point output equals bcs_at_a_point.output")
