# Every installed header compiles on its own (cmake -P script, run by the
# test installed_headers): installs the build tree BUILD_DIR into the fresh
# prefix BUILD_DIR/install-test-headers, checks that it holds every header of
# include/sarcomere, and builds, against that prefix only, one translation
# unit per header that includes it twice (the include guard) and nothing
# else. Arguments: -DSOURCE_DIR= -DBUILD_DIR= -DBUILD_TYPE=
cmake_minimum_required(VERSION 3.13.4)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result
                  OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${result}): ${command}\n${output}")
  endif()
endfunction()

set(prefix ${BUILD_DIR}/install-test-headers)
set(project ${BUILD_DIR}/install-test-headers-build)
file(REMOVE_RECURSE ${prefix} ${project})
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

set(sources)
foreach(header ${headers})
  string(REGEX REPLACE "[/.]" "_" name ${header})
  file(WRITE ${project}/${name}.cc
       "#include <${header}>\n#include <${header}>\n")
  list(APPEND sources ${name}.cc)
endforeach()
file(WRITE ${project}/CMakeLists.txt "
cmake_minimum_required(VERSION 3.13.4)
project(installed_headers CXX)
find_package(sarcomere REQUIRED)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER \${CCACHE_PROGRAM})
endif()
add_library(installed_headers OBJECT ${sources})
target_link_libraries(installed_headers sarcomere::sarcomere)
deal_ii_setup_target(installed_headers)
")
run(${CMAKE_COMMAND} -S ${project} -B ${project}/build
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
# One compiler per core: the translation units are independent.
cmake_host_system_information(RESULT n_cores QUERY NUMBER_OF_LOGICAL_CORES)
run(${CMAKE_COMMAND} --build ${project}/build --parallel ${n_cores})
list(LENGTH headers n_headers)
message(STATUS "${n_headers} installed headers compile on their own")
