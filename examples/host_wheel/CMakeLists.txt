# A host program that owns a wheel and uses grit only as its soil, built against an installed grit:
#   cmake -S examples/host_wheel -B build-example -DCMAKE_PREFIX_PATH=<grit prefix>
cmake_minimum_required(VERSION 3.20)
project(grit_host_wheel LANGUAGES CXX)
find_package(grit 0.1 REQUIRED)
add_executable(host_wheel main.cpp)
target_link_libraries(host_wheel PRIVATE grit::grit)
