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

add_executable(matching_bench matching_bench.cc)
target_link_libraries(matching_bench PRIVATE benchmark::benchmark artis::artis OpenMP::OpenMP_CXX)
set_target_properties(matching_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(matching_bench)

# FHDOF extraction fps on 1920x1080 video (a bench app printing figures).
add_executable(fhdof_bench fhdof_bench.cc)
target_link_libraries(fhdof_bench PRIVATE artis::artis opencv_imgproc opencv_videoio)
target_compile_definitions(fhdof_bench PRIVATE ARTIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fhdof_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(fhdof_bench)

# CNN frame features through cv::dnn: a bench app printing fps (skips absent models).
add_executable(cnn_bench cnn_bench.cc)
target_link_libraries(cnn_bench PRIVATE artis::artis)
set_target_properties(cnn_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(cnn_bench)

# On-line recognizer latency (a bench app printing figures).
if(TARGET artis::online)
  add_executable(online_bench online_bench.cc)
  target_link_libraries(online_bench PRIVATE artis::artis opencv_imgproc)
  set_target_properties(online_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  artis_set_warnings(online_bench)
endif()

# The step tracker's on-line step and end to end (a bench app printing figures).
add_executable(tracker_bench tracker_bench.cc)
target_link_libraries(tracker_bench PRIVATE artis::artis)
set_target_properties(tracker_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(tracker_bench)
# HOF/MBH per frame at 640x480 beside the flow (Google Benchmark).
add_executable(motion_bench motion_bench.cc)
target_link_libraries(motion_bench PRIVATE benchmark::benchmark artis::artis opencv_imgproc
                      opencv_videoio)
target_compile_definitions(motion_bench PRIVATE ARTIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(motion_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(motion_bench)

# MediaPipe Hands through cv::dnn: model forwards and two tracked hands at
# 640 x 480 on 2 OpenCV threads (skips absent models / data).
add_executable(hands_bench hands_bench.cc)
target_link_libraries(hands_bench PRIVATE benchmark::benchmark artis::artis opencv_dnn opencv_imgproc)
target_compile_definitions(hands_bench PRIVATE ARTIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(hands_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
artis_set_warnings(hands_bench)
