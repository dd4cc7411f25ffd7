cmake_minimum_required(VERSION 3.16)
project(gpipm_system_tests LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(gpipm_container REQUIRED)

# Components that misbehave on purpose, to test what the container and launcher do about it.
add_library(gpipm_test_components SHARED src/test_components.cpp)
target_link_libraries(gpipm_test_components PRIVATE gpipm_container::gpipm_container)
gpipm_register_component(gpipm_test_components
  "gpipm_system_tests::Thrower"
  "gpipm_system_tests::Crasher"
  "gpipm_system_tests::Echo")
install(TARGETS gpipm_test_components LIBRARY DESTINATION lib)

# One participant that announces itself and exits 0 once it has heard N-1 others.
add_executable(discovery_peer src/discovery_peer.cpp)
target_link_libraries(discovery_peer PRIVATE gpipm_container::gpipm_container)
install(TARGETS discovery_peer DESTINATION lib/gpipm_system_tests)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  set(GPIPM_TEST_DOMAIN_BASE 170)
  set(data "${CMAKE_CURRENT_SOURCE_DIR}/data")
  set(ws "${CMAKE_CURRENT_SOURCE_DIR}/..")
  foreach(t IN ITEMS test_launch_system test_component_cli test_discovery_scale test_learning_system
                 test_perception_system)
    gpipm_add_gtest(${t} src/${t}.cpp src/process_helpers.cpp LIBS gpipm_container::gpipm_container TIMEOUT 300)
    target_compile_definitions(${t} PRIVATE GPIPM_SYSTEM_TEST_DATA="${data}" GPIPM_WORKSPACE="${ws}")
  endforeach()
  # The simulation's components driven over DDS.
  find_package(yaml-cpp REQUIRED)
  gpipm_add_gtest(test_sim_system src/test_sim_system.cpp src/process_helpers.cpp
    LIBS gpipm_container::gpipm_container yaml-cpp TIMEOUT 300)
  target_compile_definitions(test_sim_system PRIVATE GPIPM_SYSTEM_TEST_DATA="${data}" GPIPM_WORKSPACE="${ws}")
  # Recorder and player as processes: record, SIGINT and SIGKILL, split, QoS, play byte for byte.
  find_package(gpipm_bag REQUIRED)
  gpipm_add_gtest(test_bag_system src/test_bag_system.cpp src/process_helpers.cpp
    LIBS gpipm_container::gpipm_container gpipm_bag::gpipm_bag TIMEOUT 600)
  target_compile_definitions(test_bag_system PRIVATE GPIPM_SYSTEM_TEST_DATA="${data}" GPIPM_WORKSPACE="${ws}")
  # The sorting demo end to end, and the scene model's unexpected changes.
  gpipm_add_gtest(test_sorting_system src/test_sorting_system.cpp src/process_helpers.cpp src/sorting_test_data.cpp
    LIBS gpipm_container::gpipm_container gpipm_bag::gpipm_bag TIMEOUT 900)
  target_compile_definitions(test_sorting_system PRIVATE GPIPM_SYSTEM_TEST_DATA="${data}" GPIPM_WORKSPACE="${ws}")
  # The demo with DDS Security: every process its own enclave; strangers see nothing.
  gpipm_add_gtest(test_security_system src/test_security_system.cpp src/process_helpers.cpp src/sorting_test_data.cpp
    LIBS gpipm_container::gpipm_container gpipm_bag::gpipm_bag TIMEOUT 600)
  target_compile_definitions(test_security_system PRIVATE GPIPM_SYSTEM_TEST_DATA="${data}" GPIPM_WORKSPACE="${ws}")
  # Two minutes of the soak run (bench/soak): no thread, descriptor or sample leaks, memory bounded.
  gpipm_add_gtest(test_soak_system src/test_soak_system.cpp src/process_helpers.cpp src/sorting_test_data.cpp
    LIBS gpipm_container::gpipm_container gpipm_bag::gpipm_bag TIMEOUT 600)
  target_compile_definitions(test_soak_system PRIVATE GPIPM_SYSTEM_TEST_DATA="${data}" GPIPM_WORKSPACE="${ws}")
  # The demo over several hosts (network namespaces on a private bridge), needs root.
  gpipm_add_gtest(test_multihost_system src/test_multihost_system.cpp src/process_helpers.cpp src/test_network.cpp
    src/sorting_test_data.cpp
    LIBS gpipm_container::gpipm_container gpipm_bag::gpipm_bag TIMEOUT 900)
  target_compile_definitions(test_multihost_system PRIVATE GPIPM_SYSTEM_TEST_DATA="${data}" GPIPM_WORKSPACE="${ws}")
endif()
