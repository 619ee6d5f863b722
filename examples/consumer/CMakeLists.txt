# A minimal robot-controller-like project that embeds ARTiS through
# find_package(artis). Built by scripts/test_consumer.sh against the
# installed tree.
cmake_minimum_required(VERSION 3.22)
project(artis_consumer LANGUAGES C CXX)
find_package(artis 0.1 REQUIRED)
add_executable(artis_consumer main.cc)
target_link_libraries(artis_consumer PRIVATE artis::artis)
