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
  # A system test: src/NAME.cpp with the process helpers and EXTRA sources, told where the test data and the
  # workspace are.
  function(gpipm_system_test name)
    cmake_parse_arguments(S "" "TIMEOUT" "EXTRA;LIBS" ${ARGN})
    list(TRANSFORM S_EXTRA PREPEND src/)
    gpipm_add_gtest(${name} src/${name}.cpp src/process_helpers.cpp ${S_EXTRA}
      LIBS gpipm_container::gpipm_container ${S_LIBS} TIMEOUT ${S_TIMEOUT})
    target_compile_definitions(${name} PRIVATE GPIPM_SYSTEM_TEST_DATA="${data}" GPIPM_WORKSPACE="${ws}")
  endfunction()
  foreach(t IN ITEMS test_launch_system test_component_cli test_discovery_scale test_learning_system
                 test_perception_system)
    gpipm_system_test(${t} TIMEOUT 300)
  endforeach()
  # The simulation's components driven over DDS.
  find_package(yaml-cpp REQUIRED)
  gpipm_system_test(test_sim_system LIBS yaml-cpp TIMEOUT 300)
  # Recorder and player as processes: record, SIGINT and SIGKILL, split, QoS, play byte for byte.
  find_package(gpipm_bag REQUIRED)
  gpipm_system_test(test_bag_system LIBS gpipm_bag::gpipm_bag TIMEOUT 600)
  # The sorting demo end to end, and the scene model's unexpected changes.
  gpipm_system_test(test_sorting_system EXTRA sorting_test_data.cpp LIBS gpipm_bag::gpipm_bag TIMEOUT 900)
  # The demo with DDS Security: every process its own enclave; strangers see nothing.
  gpipm_system_test(test_security_system EXTRA sorting_test_data.cpp LIBS gpipm_bag::gpipm_bag TIMEOUT 600)
  # Two minutes of the soak run (bench/soak): no thread, descriptor or sample leaks, memory bounded.
  gpipm_system_test(test_soak_system EXTRA sorting_test_data.cpp LIBS gpipm_bag::gpipm_bag TIMEOUT 600)
  # The demo over several hosts (network namespaces on a private bridge), needs root.
  gpipm_system_test(test_multihost_system EXTRA test_network.cpp sorting_test_data.cpp LIBS gpipm_bag::gpipm_bag
    TIMEOUT 900)
endif()
