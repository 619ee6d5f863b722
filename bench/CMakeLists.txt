# Benchmarks (bench apps printing figures; not tests). Output in bin/.
add_executable(fhdof_bench fhdof_bench.cc)
target_link_libraries(fhdof_bench PRIVATE artis::artis opencv_imgproc opencv_videoio)
target_compile_definitions(fhdof_bench PRIVATE ARTIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fhdof_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(fhdof_bench)
