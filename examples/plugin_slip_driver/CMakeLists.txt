# Driver plugins (a wheel driver and a joint driver) built against an installed grit's headers:
#   cmake -S examples/plugin_slip_driver -B build-driver -DCMAKE_PREFIX_PATH=<grit prefix>
cmake_minimum_required(VERSION 3.20)
project(grit_plugin_slip_driver LANGUAGES C)
find_package(grit 0.1 REQUIRED)
add_library(slip_driver MODULE slip_driver.c)
target_link_libraries(slip_driver PRIVATE grit::plugin m)
set_target_properties(slip_driver PROPERTIES C_VISIBILITY_PRESET hidden PREFIX "lib")
