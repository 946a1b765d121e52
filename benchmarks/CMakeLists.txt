# Benchmarks of quadrature-point kernels; not run by ctest and not built by
# default: cmake --build build --target bcs_work_precision assembly_ad_overhead
add_executable(bcs_work_precision EXCLUDE_FROM_ALL bcs_work_precision.cc)
target_include_directories(bcs_work_precision
                           PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(bcs_work_precision sarcomere_lib)
target_compile_options(bcs_work_precision PRIVATE -Wall -Wextra)
sarcomere_setup_target(bcs_work_precision)

add_executable(assembly_ad_overhead EXCLUDE_FROM_ALL assembly_ad_overhead.cc)
target_link_libraries(assembly_ad_overhead sarcomere_lib)
target_compile_options(assembly_ad_overhead PRIVATE -Wall -Wextra)
sarcomere_setup_target(assembly_ad_overhead)
