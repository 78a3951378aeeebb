find_package(Catch2 REQUIRED)
include(Catch)
# The granular engine's tests: they link no Bullet, assimp, HDF5 or yaml-cpp, and build and run
# with GRIT_WITH_RIGID=OFF.
add_executable(grit_granular_tests
  main.cpp
  unit/granular/TestClumpTemplate.cpp
  unit/granular/TestHertzImpact.cpp
  unit/granular/TestObliqueImpact.cpp
  unit/granular/TestTangential.cpp
  unit/granular/TestSphereOnPlane.cpp
  unit/granular/TestJkr.cpp
  unit/granular/TestClumpMotion.cpp
  unit/granular/TestConservation.cpp
  unit/granular/TestHistory.cpp
  unit/granular/TestDeterminism.cpp
  unit/granular/TestNeighborGrid.cpp
  unit/granular/TestMaterial.cpp
  unit/granular/TestPluginLoading.cpp
  unit/granular/TestWallRemoval.cpp
  unit/granular/TestNonFinite.cpp
  unit/granular/TestHealthWatch.cpp
  unit/core/TestNumberText.cpp
  unit/granular/TestSurfaceMap.cpp
  unit/granular/TestBedFill.cpp
  unit/granular/TestActiveRegion.cpp
  unit/plugins/TestContactGolden.cpp
  unit/granular/TestMeshWall.cpp
  unit/granular/TestMovingWall.cpp
)
target_include_directories(grit_granular_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grit_granular_tests PRIVATE grit_plugins Catch2::Catch2)
target_compile_definitions(grit_granular_tests PRIVATE GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The example plugin (C, include/grit/Plugin.h only), built in the tree for the tests.
add_library(grit_test_plugin MODULE ${PROJECT_SOURCE_DIR}/examples/plugin_linear_spring/linear_spring.c)
target_include_directories(grit_test_plugin PRIVATE ${PROJECT_SOURCE_DIR}/include)
set_target_properties(grit_test_plugin PROPERTIES C_VISIBILITY_PRESET hidden)
add_dependencies(grit_granular_tests grit_test_plugin)
target_compile_definitions(grit_granular_tests PRIVATE GRIT_TEST_PLUGIN_PATH="$<TARGET_FILE:grit_test_plugin>")
catch_discover_tests(grit_granular_tests)
if(NOT GRIT_WITH_RIGID)
  return()
endif()

# Everything above the granular engine: rigid bodies, coupling, scenes, files, the run machinery.
add_executable(grit_tests
  main.cpp
  unit/app/TestRunChecks.cpp
  unit/rigid/TestMeshImport.cpp
  unit/rigid/TestRigidWorld.cpp
  unit/rigid/TestMeshMass.cpp
  unit/rigid/TestRigidJoints.cpp
  unit/coupling/TestWheelRig.cpp
  unit/coupling/TestJointDrivers.cpp
  unit/coupling/TestCoupledStepper.cpp
  unit/coupling/TestLibraryDrivers.cpp
  unit/scene/TestSceneErrors.cpp
  unit/scene/TestSceneRoundTrip.cpp
  unit/scene/TestBedFactory.cpp
  unit/scene/TestSceneWheel.cpp
  unit/scene/TestTrack.cpp
  unit/scene/TestBodySinkage.cpp
  unit/io/TestH5File.cpp
  unit/app/TestResume.cpp
)
target_include_directories(grit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grit_tests PRIVATE grit_app grit_plugins grit_driver_plugins grit_rigid grit_coupling Catch2::Catch2)
target_compile_definitions(grit_tests PRIVATE GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRIT_TEST_BED_DIR="${CMAKE_CURRENT_BINARY_DIR}/scene-tests/beds")
add_library(grit_test_driver_plugin MODULE ${PROJECT_SOURCE_DIR}/examples/plugin_slip_driver/slip_driver.c)
target_include_directories(grit_test_driver_plugin PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(grit_test_driver_plugin PRIVATE m)
set_target_properties(grit_test_driver_plugin PROPERTIES C_VISIBILITY_PRESET hidden)
add_library(grit_test_side_effect_plugin MODULE plugins/SideEffectPlugin.cpp)
target_include_directories(grit_test_side_effect_plugin PRIVATE ${PROJECT_SOURCE_DIR}/include)
add_dependencies(grit_tests grit_test_side_effect_plugin grit_test_plugin grit_test_driver_plugin)
target_compile_definitions(grit_tests PRIVATE
  GRIT_TEST_SIDE_EFFECT_PLUGIN_PATH="$<TARGET_FILE:grit_test_side_effect_plugin>"
  GRIT_TEST_PLUGIN_PATH="$<TARGET_FILE:grit_test_plugin>"
  GRIT_TEST_DRIVER_PLUGIN_PATH="$<TARGET_FILE:grit_test_driver_plugin>")
catch_discover_tests(grit_tests)

# The public API as a host uses it: <grit/grit.h> and libgrit.so, nothing private.
add_executable(grit_api_tests main.cpp unit/api/TestSoil.cpp)
target_link_libraries(grit_api_tests PRIVATE grit::grit Catch2::Catch2 OpenMP::OpenMP_CXX)
target_compile_definitions(grit_api_tests PRIVATE GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(grit_api_tests)

# Scene-file tests: `grit test` runs each scene under tests/scenes and checks its expect block.
file(GLOB GRIT_SCENE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.yaml)
foreach(scene ${GRIT_SCENE_TESTS})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME scene.${name}
    COMMAND grit test ${scene} -o ${CMAKE_CURRENT_BINARY_DIR}/scene-tests
            --set variables.bed_dir=${CMAKE_CURRENT_BINARY_DIR}/scene-tests/beds)
endforeach()

# The HDF5 layout read back by Python (h5py), and a run killed by SIGKILL leaving a readable file.
add_test(NAME io.hdf5_layout_h5py
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/layout_test.sh $<TARGET_FILE:grit> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/layout-test)
add_test(NAME io.sigkill_leaves_readable_result
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/kill_run.sh $<TARGET_FILE:grit> ${CMAKE_CURRENT_SOURCE_DIR}/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/kill-test)
add_test(NAME io.sigterm_checkpoint_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/signal_resume.sh $<TARGET_FILE:grit> ${CMAKE_CURRENT_SOURCE_DIR}/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/signal-test)
add_test(NAME io.concurrent_writers_refused
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/concurrent_run.sh $<TARGET_FILE:grit> ${CMAKE_CURRENT_SOURCE_DIR}/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/concurrent-test)
add_test(NAME io.disk_full_keeps_result
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/disk_full.sh $<TARGET_FILE:grit> ${CMAKE_CURRENT_SOURCE_DIR}/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/disk-full-test)
add_test(NAME plugins.grit_run_loads_library
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plugin_run.sh $<TARGET_FILE:grit> $<TARGET_FILE:grit_test_plugin>
          ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/plugin-run-test)
add_test(NAME io.signal_stops_bed_build
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/signal_bed.sh $<TARGET_FILE:grit> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/signal-bed-test)
add_test(NAME tools.r2 COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_r2.py)
add_test(NAME tools.study_materials COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_study_materials.py)
add_test(NAME tools.study_stats COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_study_stats.py)
add_test(NAME tools.study COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_study.py)
add_test(NAME tools.study_cost COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_study_cost.py $<TARGET_FILE:grit>)
add_test(NAME tools.validation_report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_validation_report.py)
add_test(NAME tools.window_halves COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_window_halves.py)
add_test(NAME tools.window_paired COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_window_paired.py)
add_test(NAME tools.run_in COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_run_in.py)
add_test(NAME tools.sweep_run COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_sweep_run.py)
add_test(NAME tools.track_sinkage COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_track_sinkage.py)
add_test(NAME tools.plot_vehicle COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_plot_vehicle.py)
# Mutated scene files: every one is accepted or refused as bad input naming a scene file, never a
# crash; the same given as --set overrides; and a few mutations of two small scenes are run as well.
add_test(NAME tools.fuzz_scenes
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fuzz_scenes --grit $<TARGET_FILE:grit> --per-file 25)
add_test(NAME tools.fuzz_scenes_set
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fuzz_scenes --grit $<TARGET_FILE:grit> --per-file 15 --seed 2 --via-set)
add_test(NAME tools.fuzz_scenes_run
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fuzz_scenes --grit $<TARGET_FILE:grit> --per-file 30 --run
          ${CMAKE_CURRENT_SOURCE_DIR}/scenes/jkr_pull_off.yaml ${CMAKE_CURRENT_SOURCE_DIR}/scenes/chung_ooi_3_restitution.yaml)
# Damaged checkpoints and bed files: refused by name, never a crash or a resume that took NaN.
add_test(NAME tools.fuzz_checkpoint
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fuzz_h5 ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_rig.yaml
          --grit $<TARGET_FILE:grit> --sample 24)
add_test(NAME tools.fuzz_bed
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fuzz_h5 ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_rig.yaml
          --grit $<TARGET_FILE:grit> --bed --sample 10)
# Single flipped bits: refused by their checksums, or landing where nothing is read.
add_test(NAME tools.fuzz_checkpoint_flips
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fuzz_h5 ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_rig.yaml
          --grit $<TARGET_FILE:grit> --flips 8 --seed 3)
add_test(NAME tools.fuzz_bed_flips
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fuzz_h5 ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_rig.yaml
          --grit $<TARGET_FILE:grit> --bed --flips 8 --seed 3)
add_test(NAME tools.sweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/sweep_test.sh $<TARGET_FILE:grit> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/sweep-test)
# The granular engine alone: configured with Bullet, assimp, HDF5 and yaml-cpp unfindable.
add_test(NAME build.granular_only
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/granular_only.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/granular-only)
# grit installed to a prefix and used from another CMake project (examples/host_wheel).
add_test(NAME install.host_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/install_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install-test)
# Wheel and joint drivers from a plugin library, against the built-ins bitwise.
add_test(NAME plugins.grit_run_loads_drivers
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/driver_plugin_run.sh $<TARGET_FILE:grit>
          $<TARGET_FILE:grit_test_driver_plugin> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/driver-plugin-test)
# grit check's estimate of a run against the run, and progress lines in a log.
add_test(NAME app.run_report
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/run_report.sh $<TARGET_FILE:grit> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/run-report-test)
add_test(NAME app.summarize
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/summarize_test.sh $<TARGET_FILE:grit> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/summarize-test)
# The resting wheel with two soil steps per rigid step (solver.soil_substeps): its weight still
# carried within 1 %. (Its horizontal force at rest, which the carriage holds, is statically
# indeterminate after the drop and is not compared.)
add_test(NAME scene.wheel_rest_soil_substeps_2
  COMMAND grit test ${CMAKE_CURRENT_SOURCE_DIR}/scenes/wheel_rest.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/substep-tests
          --set variables.bed_dir=${CMAKE_CURRENT_BINARY_DIR}/scene-tests/beds --set solver.soil_substeps=2
          --set output.timeseries_every=2
          --set "expect=[{name: wheel weight carried, quantity: vertical_force, stat: mean, time: [0.8, 1.4], value: 980.33, tolerance: 0.01}]")
