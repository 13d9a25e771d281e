# The worked example as an outside project would build it, against an
# installed ricecal (scripts/check-install.sh):
#   cmake -S core/examples -B build/examples -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build/examples
# (In the source tree core/CMakeLists.txt builds the same file as core_example_pour_on_beam.)
cmake_minimum_required(VERSION 3.22)
project(ricecal_core_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ricecal 0.1 REQUIRED)
add_executable(pour_on_beam pour_on_beam.cpp)
target_link_libraries(pour_on_beam PRIVATE ricecal::core)
