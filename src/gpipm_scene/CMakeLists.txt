cmake_minimum_required(VERSION 3.16)
project(gpipm_scene LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

option(BUILD_TESTING "Build the GoogleTest tests (they need gpipm_sim)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)  # Debian's liboctomap-dev: imported target `octomap` (with octomath)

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
install(EXPORT gpipm_sceneTargets NAMESPACE gpipm_scene:: DESTINATION share/gpipm_scene/cmake)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/gpipm_sceneConfig.cmake"
"include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(octomap)
include(\"\${CMAKE_CURRENT_LIST_DIR}/gpipm_sceneTargets.cmake\")
")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/gpipm_sceneConfig.cmake" DESTINATION share/gpipm_scene/cmake)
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
