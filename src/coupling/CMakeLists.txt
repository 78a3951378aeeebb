# The DEM <-> Bullet exchange of the wheel rig and of vehicles.
add_library(grit_coupling STATIC WheelRig.cpp BodyCoupling.cpp CoupledStepper.cpp LibraryDrivers.cpp)
target_link_libraries(grit_coupling PUBLIC grit_granular grit_rigid)
