cmake_minimum_required(VERSION 3.16)
project(gpipm_sorting LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
gpipm_public_dependency(gpipm_perception)
gpipm_public_dependency(gpipm_learning)
gpipm_public_dependency(gpipm_sim)
gpipm_public_dependency(gpipm_scene)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(fmt REQUIRED)
gpipm_public_dependency(gpipm_viz)

# Policies, the DDS-free sorting session and its picture.
add_library(gpipm_sorting SHARED
  src/policies.cpp
  src/interactive_policy.cpp
  src/sorting_loop.cpp
  src/track_evidence.cpp
  src/category_sizes.cpp
  src/input_pause.cpp
  src/recogniser.cpp
  src/scene_observation.cpp
  src/sorting_session.cpp
  src/session_plot.cpp
  src/cycle_summary.cpp
  src/evaluation_plot.cpp
  src/operator_dialogue.cpp
  src/session_learning.cpp
  src/operator_labels.cpp)
target_include_directories(gpipm_sorting PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(gpipm_sorting PUBLIC Eigen3::Eigen gpipm_perception::gpipm_perception
  gpipm_perception::gpipm_perception_parameters gpipm_learning::gpipm_learning gpipm_sim::gpipm_sim
  gpipm_scene::gpipm_scene PRIVATE ${OpenCV_LIBS} gpipm_viz::gpipm_viz fmt::fmt)
install(TARGETS gpipm_sorting EXPORT gpipm_sortingTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
gpipm_install_config()

# The SceneModel and SortingCoordinator components.
find_package(gpipm_interfaces REQUIRED)
find_package(gpipm_runtime REQUIRED)
add_library(gpipm_sorting_components SHARED
  src/components/scene_model_node.cpp
  src/components/sorting_coordinator.cpp
  src/components/coordinator_parameters.cpp
  src/components/coordinator_messages.cpp)
target_link_libraries(gpipm_sorting_components PRIVATE gpipm_sorting gpipm_runtime::gpipm_runtime
  gpipm_interfaces::gpipm_interfaces gpipm_viz::gpipm_viz)
gpipm_register_component(gpipm_sorting_components "gpipm_sorting::SceneModel" "gpipm_sorting::SortingCoordinator")
install(TARGETS gpipm_sorting_components LIBRARY DESTINATION lib)

# `gpipm sort evaluate|report|compare` (lib/gpipm_sorting/gpipm-sort).
find_package(gpipm_bag REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
add_executable(gpipm-sort src/cli/sort_main.cpp src/cli/sort_evaluate.cpp src/cli/session_report.cpp src/cli/session_compare.cpp
  src/cli/tty_operator.cpp src/cli/open_set_tally.cpp src/cli/correction_tally.cpp)
target_link_libraries(gpipm-sort PRIVATE gpipm_sorting gpipm_bag::gpipm_bag gpipm_interfaces::gpipm_interfaces
  gpipm_runtime::gpipm_runtime CLI11::CLI11)
install(TARGETS gpipm-sort DESTINATION lib/gpipm_sorting)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(name test_policies test_sorting_loop test_input_pause
                 test_operator_dialogue test_session_learning test_operator_labels)
    add_executable(${name} test/${name}.cpp)
    target_link_libraries(${name} PRIVATE gpipm_sorting GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endforeach()
  # `gpipm-sort --operator tty` as a process over DDS, in domains of its own (180..).
  set(GPIPM_TEST_DOMAIN_BASE 180)
  gpipm_add_gtest(test_tty_operator test/test_tty_operator.cpp
    LIBS gpipm_runtime::gpipm_runtime gpipm_interfaces::gpipm_interfaces TIMEOUT 180)
  target_compile_definitions(test_tty_operator PRIVATE GPIPM_SORT_EXECUTABLE="$<TARGET_FILE:gpipm-sort>")
  add_dependencies(test_tty_operator gpipm-sort)
  # The session picture, and `gpipm sort` as a process (help, output folders, the training's progress).
  add_executable(test_session_plot test/test_session_plot.cpp)
  target_link_libraries(test_session_plot PRIVATE gpipm_sorting opencv_imgcodecs GTest::gtest_main)
  gtest_discover_tests(test_session_plot DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
  gpipm_add_command_test(test_sort_command gpipm-sort GPIPM_SORT_EXECUTABLE LIBS gpipm_sorting gpipm_bag::gpipm_bag
    gpipm_interfaces::gpipm_interfaces gpipm_runtime::gpipm_runtime)
endif()
