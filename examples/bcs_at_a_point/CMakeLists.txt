# A program of one's own that uses the installed sarcomere library:
#   cmake --install build --prefix $HOME/sarcomere
#   cmake -S examples/bcs_at_a_point -B build-example \
#         -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=$HOME/sarcomere
#   cmake --build build-example && build-example/bcs_at_a_point
cmake_minimum_required(VERSION 3.13.4)

# deal_ii_setup_target needs Debug or Release; use the one sarcomere was
# built with.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()
project(bcs_at_a_point CXX)

# After project(): sarcomere's package, which also finds the deal.II it was
# built with (and so deal_ii_setup_target).
find_package(sarcomere 0.1 REQUIRED HINTS ${SARCOMERE_DIR} $ENV{SARCOMERE_DIR})

add_executable(bcs_at_a_point bcs_at_a_point.cc)
target_link_libraries(bcs_at_a_point sarcomere::sarcomere)
deal_ii_setup_target(bcs_at_a_point)
