# A C++17 program that embeds the installed parafoil_am package:
#   cmake -S examples/cpp -B build-cpp -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-cpp && build-cpp/pfam-cpp-sim
cmake_minimum_required(VERSION 3.16)
project(pfam_cpp_sim LANGUAGES CXX)

find_package(parafoil_am 1.0 REQUIRED)

add_executable(pfam-cpp-sim sim.cpp)
target_link_libraries(pfam-cpp-sim PRIVATE parafoil_am::parafoil_am)
target_compile_features(pfam-cpp-sim PRIVATE cxx_std_17)
set_target_properties(pfam-cpp-sim PROPERTIES CXX_EXTENSIONS OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pfam-cpp-sim PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
endif()
