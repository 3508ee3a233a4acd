# A project of someone else's that builds on an installed spinflate (tests/install/CMakeLists.txt
# installs, then configures and builds this against the prefix).
cmake_minimum_required(VERSION 3.22)
project(spinflate_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(spinflate 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE spinflate::study)
