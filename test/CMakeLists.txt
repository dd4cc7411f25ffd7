cmake_minimum_required(VERSION 3.16)
project(gpipm_system_tests LANGUAGES C CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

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

# A stand-in for a ROS 2 process on rmw_cyclonedds, with nothing of gpipm in it: its types come from IDL in rmw's
# DDS names (ros2_peer/idl), compiled by idlc's C generator without type information (-t), as rmw announces none.
find_package(CycloneDDS REQUIRED)
find_program(GPIPM_IDLC idlc REQUIRED)
set(peer_idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/ros2_peer/idl)
set(peer_out ${CMAKE_CURRENT_BINARY_DIR}/ros2_peer_types)
file(GLOB peer_idl CONFIGURE_DEPENDS ${peer_idl_dir}/*.idl)
set(peer_sources "")
foreach(idl IN LISTS peer_idl)
  get_filename_component(stem ${idl} NAME_WE)
  add_custom_command(OUTPUT ${peer_out}/${stem}.c ${peer_out}/${stem}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${peer_out}
    COMMAND ${GPIPM_IDLC} -t -f case-sensitive -x final -I ${peer_idl_dir} -o ${peer_out} ${idl}
    DEPENDS ${peer_idl}
    COMMENT "idlc (C, no type information): ${stem}.idl"
    VERBATIM)
  list(APPEND peer_sources ${peer_out}/${stem}.c)
endforeach()
add_executable(ros2_peer ros2_peer/ros2_peer.cpp ${peer_sources})
target_include_directories(ros2_peer PRIVATE ${peer_out})
target_link_libraries(ros2_peer PRIVATE CycloneDDS::ddsc)
install(TARGETS ros2_peer DESTINATION lib/gpipm_system_tests)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  set(GPIPM_TEST_DOMAIN_BASE 170)
  set(data "${CMAKE_CURRENT_SOURCE_DIR}/data")
  set(ws "${CMAKE_CURRENT_SOURCE_DIR}/..")
  # The process helpers and the sorting test data, compiled once for all the system tests (each test compiled
  # them again before).
  find_package(gpipm_bag REQUIRED)
  add_library(gpipm_system_test_support STATIC src/process_helpers.cpp src/sorting_test_data.cpp
    src/session_replay.cpp)
  target_link_libraries(gpipm_system_test_support PUBLIC gpipm_container::gpipm_container gpipm_bag::gpipm_bag
    GTest::gtest)
  target_compile_definitions(gpipm_system_test_support PUBLIC
    GPIPM_SYSTEM_TEST_DATA="${data}" GPIPM_WORKSPACE="${ws}")
  # A system test: src/NAME.cpp with the process helpers and EXTRA sources, told where the test data and the
  # workspace are.
  function(gpipm_system_test name)
    cmake_parse_arguments(S "" "TIMEOUT" "EXTRA;LIBS" ${ARGN})
    list(TRANSFORM S_EXTRA PREPEND src/)
    gpipm_add_gtest(${name} src/${name}.cpp ${S_EXTRA}
      LIBS gpipm_system_test_support ${S_LIBS} TIMEOUT ${S_TIMEOUT})
  endfunction()
  foreach(t IN ITEMS test_launch_system test_component_cli test_discovery_scale test_learning_system
                 test_perception_system test_help_system)
    gpipm_system_test(${t} TIMEOUT 300)
  endforeach()
  # "Algorithms live in plain libraries with no DDS in them": checked on the installed libraries' dependencies.
  set(algorithm_libraries "")
  foreach(pkg IN ITEMS perception learning scene sim sorting calibration viz)
    find_package(gpipm_${pkg} REQUIRED)
    list(APPEND algorithm_libraries "$<TARGET_FILE:gpipm_${pkg}::gpipm_${pkg}>")
  endforeach()
  add_test(NAME AlgorithmLibrariesNeedNoDds
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/src/no_dds_in_algorithms.sh ${algorithm_libraries})
  # The simulation's components driven over DDS.
  find_package(yaml-cpp REQUIRED)
  gpipm_system_test(test_sim_system LIBS yaml-cpp TIMEOUT 300)
  # Recorder and player as processes: record, SIGINT and SIGKILL, split, QoS, play byte for byte.
  find_package(gpipm_bag REQUIRED)
  gpipm_system_test(test_bag_system LIBS gpipm_bag::gpipm_bag TIMEOUT 600)
  # gpipm against a stand-in for a ROS 2 process (ros2_peer) and against Foxglove's libraries (npm, installed by
  # gpipm_bag in share/gpipm_bag/interop).
  gpipm_system_test(test_ros2_interop TIMEOUT 600)
  add_dependencies(test_ros2_interop ros2_peer)
  target_compile_definitions(test_ros2_interop PRIVATE GPIPM_INTEROP_DIR="${gpipm_bag_DIR}/../interop")
  # The sorting demo end to end, and the scene model's unexpected changes.
  gpipm_system_test(test_sorting_system LIBS gpipm_bag::gpipm_bag TIMEOUT 900)
  # The demo looking again from another side (LOOK_AGAIN: the arm's camera moves, the scene model fuses the view).
  gpipm_system_test(test_look_again_system LIBS gpipm_bag::gpipm_bag TIMEOUT 600)
  # The demo with DDS Security: every process its own enclave; strangers see nothing.
  gpipm_system_test(test_security_system LIBS gpipm_bag::gpipm_bag TIMEOUT 600)
  # Two minutes of the soak run (bench/soak): no thread, descriptor or sample leaks, memory bounded.
  gpipm_system_test(test_soak_system LIBS gpipm_bag::gpipm_bag TIMEOUT 600)
  # The demo over several hosts (network namespaces on a private bridge), needs root.
  gpipm_system_test(test_multihost_system EXTRA test_network.cpp LIBS gpipm_bag::gpipm_bag
    TIMEOUT 900)
endif()
