# Benchmarks: Google Benchmark binaries or bench apps printing figures, all in
# ${PROJECT_BINARY_DIR}/bin. Run them briefly; they compete with builds.
find_package(benchmark REQUIRED)

add_executable(matching_bench matching_bench.cc)
target_link_libraries(matching_bench PRIVATE benchmark::benchmark artis::artis OpenMP::OpenMP_CXX)
set_target_properties(matching_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(matching_bench)

if(TARGET artis::deep)
  add_executable(artis_cnn_bench cnn_bench.cc)
  target_link_libraries(artis_cnn_bench PRIVATE artis::artis)
  set_target_properties(artis_cnn_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  artis_set_warnings(artis_cnn_bench)
endif()

if(TARGET artis::online)
  add_executable(online_bench online_bench.cc)
  target_link_libraries(online_bench PRIVATE artis::artis opencv_imgproc)
  set_target_properties(online_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  artis_set_warnings(online_bench)
endif()
