# Benchmarks (bench apps printing figures).
find_package(benchmark REQUIRED)

add_executable(matching_bench matching_bench.cc)
target_link_libraries(matching_bench PRIVATE benchmark::benchmark artis::artis OpenMP::OpenMP_CXX)
set_target_properties(matching_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(matching_bench)
