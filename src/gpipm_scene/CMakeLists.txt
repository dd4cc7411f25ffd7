cmake_minimum_required(VERSION 3.16)
project(gpipm_scene LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

option(BUILD_TESTING "Build the GoogleTest tests (they need gpipm_sim)" ON)

gpipm_public_dependency(Eigen3 3.3 NO_MODULE)
gpipm_public_dependency(octomap)  # Debian's liboctomap-dev: imported target `octomap` (with octomath)

# The scene model is one plain library: no DDS, so the sorting components and tests can use it directly.
add_library(gpipm_scene SHARED
  src/scene_parameters.cpp
  src/observation.cpp
  src/voxel_set.cpp
  src/view_evidence.cpp
  src/occupancy_map.cpp
  src/class_belief.cpp
  src/track.cpp
  src/association.cpp
  src/track_status_machine.cpp
  src/scene_model.cpp)
target_include_directories(gpipm_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# octomap's headers are part of our public API (OcTreeKey, OcTree), so it is a public dependency.
target_link_libraries(gpipm_scene PUBLIC Eigen3::Eigen octomap octomath)

install(TARGETS gpipm_scene EXPORT gpipm_sceneTargets LIBRARY DESTINATION lib)
gpipm_install_config()
install(DIRECTORY include/ DESTINATION include)

# The tests and the bench render worlds with gpipm_sim (a test dependency only: the library does not need it).
if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(gpipm_sim REQUIRED)
  include(GoogleTest)
  foreach(name test_class_belief test_occupancy_map test_observation test_scene_model)
    add_executable(${name} test/${name}.cpp)
    target_link_libraries(${name} PRIVATE gpipm_scene gpipm_sim::gpipm_sim GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endforeach()
endif()

find_package(gpipm_sim QUIET)
if(gpipm_sim_FOUND)
  add_executable(gpipm_scene_integrate_bench bench/integrate_bench.cpp)
  target_link_libraries(gpipm_scene_integrate_bench PRIVATE gpipm_scene gpipm_sim::gpipm_sim)
  install(TARGETS gpipm_scene_integrate_bench RUNTIME DESTINATION lib/gpipm_scene)
else()
  message(STATUS "gpipm_scene: gpipm_sim not found; the integrate bench is not built")
endif()
