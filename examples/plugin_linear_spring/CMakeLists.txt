# A contact-model plugin built against an installed grit (only its headers: grit::plugin):
#   cmake -S examples/plugin_linear_spring -B build-plugin -DCMAKE_PREFIX_PATH=<grit prefix>
cmake_minimum_required(VERSION 3.20)
project(grit_plugin_linear_spring LANGUAGES C)
find_package(grit 0.1 REQUIRED)
add_library(linear_spring MODULE linear_spring.c)
target_link_libraries(linear_spring PRIVATE grit::plugin)
set_target_properties(linear_spring PROPERTIES C_VISIBILITY_PRESET hidden PREFIX "lib")
