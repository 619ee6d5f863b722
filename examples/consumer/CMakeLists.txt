# A minimal robot-controller-like project that embeds ARTiS through
# find_package(artis). C++ only, as a controller's project would be (the
# package must not need C). Built by scripts/test_consumer.sh against a copy
# of the installed tree.
cmake_minimum_required(VERSION 3.22)
project(consumer CXX)
find_package(artis 0.1 REQUIRED)
add_executable(artis_consumer main.cc)
target_link_libraries(artis_consumer PRIVATE artis::artis)
