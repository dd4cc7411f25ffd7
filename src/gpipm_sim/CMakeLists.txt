cmake_minimum_required(VERSION 3.16)
project(gpipm_sim LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

gpipm_public_dependency(Eigen3 3.3 NO_MODULE)
find_package(yaml-cpp REQUIRED)
# Frame pictures are written by gpipm_viz's one PNG writer (OpenCV).
find_package(gpipm_viz REQUIRED)

# The whole simulator is one plain library: no DDS, so it can be built and tested alone.
add_library(gpipm_sim SHARED
  src/random.cpp
  src/triangle_mesh.cpp
  src/convex_hull.cpp
  src/mesh_builders.cpp
  src/parametric_models.cpp
  src/mesh_io.cpp
  src/ycb_catalog.cpp
  src/stable_poses.cpp
  src/footprint.cpp
  src/world.cpp
  src/world_yaml.cpp
  src/world_generator.cpp
  src/world_draw.cpp
  src/world_presets.cpp
  src/world_clutter.cpp
  src/camera.cpp
  src/viewpoints.cpp
  src/rasteriser.cpp
  src/depth_noise.cpp
  src/rgbd_camera.cpp
  src/sim_operator.cpp
  src/frame_picture.cpp)
target_include_directories(gpipm_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(gpipm_sim PUBLIC Eigen3::Eigen PRIVATE yaml-cpp gpipm_viz::gpipm_viz)

get_filename_component(GPIPM_SIM_DEFAULT_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data" ABSOLUTE)
add_executable(gpipm_sim_render_png bench/render_png.cpp)
target_link_libraries(gpipm_sim_render_png PRIVATE gpipm_sim)
add_executable(gpipm_sim_clutter_figures bench/clutter_figures.cpp)
target_link_libraries(gpipm_sim_clutter_figures PRIVATE gpipm_sim)

install(TARGETS gpipm_sim EXPORT gpipm_simTargets LIBRARY DESTINATION lib)
gpipm_install_config()
install(TARGETS gpipm_sim_render_png gpipm_sim_clutter_figures RUNTIME DESTINATION lib/gpipm_sim)
install(DIRECTORY include/ DESTINATION include)

# The components (RgbdSensor, SimOperator): thin adapters from the library to messages.
find_package(gpipm_interfaces REQUIRED)
find_package(gpipm_runtime REQUIRED)
add_library(gpipm_sim_components SHARED
  src/components/frame_messages.cpp
  src/components/rgbd_sensor.cpp
  src/components/sim_operator_node.cpp)
target_link_libraries(gpipm_sim_components PRIVATE gpipm_sim gpipm_runtime::gpipm_runtime gpipm_interfaces::gpipm_interfaces)
gpipm_register_component(gpipm_sim_components "gpipm_sim::RgbdSensor" "gpipm_sim::SimOperator")
install(TARGETS gpipm_sim_components LIBRARY DESTINATION lib)

# `gpipm sim render|dataset` (lib/gpipm_sim/gpipm-sim): the dataset runs the perception library on rendered views.
find_package(gpipm_perception REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
add_executable(gpipm-sim src/cli/sim_main.cpp)
target_link_libraries(gpipm-sim PRIVATE gpipm_sim gpipm_perception::gpipm_perception
  gpipm_perception::gpipm_perception_parameters CLI11::CLI11)
install(TARGETS gpipm-sim DESTINATION lib/gpipm_sim)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Default data folder: the workspace's ../shared/data; GPIPM_DATA overrides it at run time.
  foreach(name test_mesh test_stable_poses test_mesh_io test_world test_camera test_operator test_world_presets)
    add_executable(${name} test/${name}.cpp)
    target_compile_definitions(${name} PRIVATE GPIPM_SIM_DEFAULT_DATA="${GPIPM_SIM_DEFAULT_DATA}")
    target_link_libraries(${name} PRIVATE gpipm_sim GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# The perception library's segmentation run on rendered worlds (a test dependency only: the library itself needs
# no PCL). Skipped, with a message, when gpipm_perception is not installed.
if(BUILD_TESTING)
  find_package(gpipm_perception QUIET)
  if(gpipm_perception_FOUND)
    add_executable(test_perception_on_rendered test/test_perception_on_rendered.cpp)
    target_link_libraries(test_perception_on_rendered PRIVATE gpipm_sim gpipm_perception::gpipm_perception
      GTest::gtest_main)
    gtest_discover_tests(test_perception_on_rendered DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  else()
    message(STATUS "gpipm_sim: gpipm_perception not found; the segmentation test on rendered worlds is not built")
  endif()
endif()

# `gpipm sim` as a process: --help per verb, output folders made before the work, a true view count.
if(BUILD_TESTING)
  gpipm_add_command_test(test_sim_command gpipm-sim GPIPM_SIM_EXE)
endif()
