find_package(benchmark REQUIRED)

add_executable(fast_hessian_bench fast_hessian_bench.cc)
target_link_libraries(fast_hessian_bench PRIVATE benchmark::benchmark artis::artis opencv_imgcodecs)
target_compile_definitions(fast_hessian_bench PRIVATE ARTIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fast_hessian_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(fast_hessian_bench)

add_executable(tpdf_bench tpdf_bench.cc)
target_link_libraries(tpdf_bench PRIVATE benchmark::benchmark artis::artis)
set_target_properties(tpdf_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(tpdf_bench)

# CNN frame features through cv::dnn: a bench app printing fps (skips absent models).
add_executable(artis_cnn_bench cnn_bench.cc)
target_link_libraries(artis_cnn_bench PRIVATE artis::artis)
set_target_properties(artis_cnn_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(artis_cnn_bench)
