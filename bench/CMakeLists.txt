find_package(benchmark REQUIRED)

add_executable(tpdf_bench tpdf_bench.cc)
target_link_libraries(tpdf_bench PRIVATE benchmark::benchmark artis::artis)
set_target_properties(tpdf_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
