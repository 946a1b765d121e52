# The header check: every installed header compiles on its own (cmake -P
# script, run by scripts/check_headers.sh):
# 1. installs the build tree BUILD_DIR into the fresh prefix
#    BUILD_DIR/install-test-headers and checks that it holds the headers of
#    include/sarcomere, every one and unchanged;
# 2. builds the target installed_headers of BUILD_DIR: one translation unit
#    per header that includes it twice (the include guard) and nothing else
#    (CMakeLists.txt), one compiler per core.
# Arguments: -DSOURCE_DIR= -DBUILD_DIR=
cmake_minimum_required(VERSION 3.13.4)

include(${CMAKE_CURRENT_LIST_DIR}/script_helpers.cmake)

set(prefix ${BUILD_DIR}/install-test-headers)
file(REMOVE_RECURSE ${prefix})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

file(GLOB_RECURSE source_headers RELATIVE ${SOURCE_DIR}/include
     ${SOURCE_DIR}/include/sarcomere/*.h)
file(GLOB_RECURSE headers RELATIVE ${prefix}/include
     ${prefix}/include/sarcomere/*.h)
list(SORT source_headers)
list(SORT headers)
if(NOT headers STREQUAL source_headers OR NOT headers)
  message(FATAL_ERROR "installed headers:\n${headers}\n"
                      "differ from include/:\n${source_headers}")
endif()
foreach(header ${headers})
  file(SHA256 ${prefix}/include/${header} installed)
  file(SHA256 ${SOURCE_DIR}/include/${header} source)
  if(NOT installed STREQUAL source)
    message(FATAL_ERROR "installed ${header} differs from include/${header}")
  endif()
  string(REGEX REPLACE "[/.]" "_" name ${header})
  if(NOT EXISTS ${BUILD_DIR}/installed_headers/${name}.cc)
    message(FATAL_ERROR "the header check has no translation unit for "
                        "${header}: run cmake on ${BUILD_DIR} again")
  endif()
endforeach()

cmake_host_system_information(RESULT n_cores QUERY NUMBER_OF_LOGICAL_CORES)
run(${CMAKE_COMMAND} --build ${BUILD_DIR} --target installed_headers
    --parallel ${n_cores})
list(LENGTH headers n_headers)
message(STATUS "${n_headers} installed headers compile on their own")
