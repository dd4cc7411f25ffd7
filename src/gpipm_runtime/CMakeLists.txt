cmake_minimum_required(VERSION 3.16)
project(gpipm_runtime LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

gpipm_public_dependency(gpipm_interfaces)
gpipm_public_dependency(CycloneDDS)
gpipm_public_dependency(yaml-cpp)
gpipm_public_dependency(Eigen3 3.3 NO_MODULE)
gpipm_public_dependency(Threads)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # only to keep it alive until DDS Security's threads end

add_library(gpipm_runtime SHARED
  src/cdr_buffer_pool.cpp
  src/clock.cpp
  src/component_loader.cpp
  src/context.cpp
  src/dds_error.cpp
  src/dds_topic.cpp
  src/executor.cpp
  src/graph.cpp
  src/intra_process.cpp
  src/logger.cpp
  src/names.cpp
  src/node.cpp
  src/parameter_file.cpp
  src/parameter_msg.cpp
  src/parameter_store.cpp
  src/parameter_value.cpp
  src/peer_status.cpp
  src/publisher.cpp
  src/qos.cpp
  src/raw_cdr_type.cpp
  src/ros_graph.cpp
  src/ros_args.cpp
  src/security.cpp
  src/service.cpp
  src/signal_pipe.cpp
  src/subscription.cpp
  src/suggestion.cpp
  src/component_parameters.cpp
  src/thread_pool.cpp
  src/timer.cpp
  src/transform_buffer.cpp
  src/transforms.cpp
  src/unique_fd.cpp
  src/waitable.cpp
)
target_include_directories(gpipm_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(gpipm_runtime
  PUBLIC gpipm_interfaces::gpipm_interfaces CycloneDDS::ddsc Eigen3::Eigen Threads::Threads
  PUBLIC yaml-cpp PRIVATE ${CMAKE_DL_LIBS} OpenSSL::Crypto)
target_compile_definitions(gpipm_runtime PRIVATE
  GPIPM_RUNTIME_INSTALL_SHARE="${CMAKE_INSTALL_PREFIX}/share/gpipm_runtime")
# Cyclone's security plugins (Debian puts them in a private directory beside libddsc); without them a keystore in
# the environment is an error at participant creation.
find_path(GPIPM_DDS_SECURITY_PLUGIN_DIR libdds_security_auth.so
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/local/lib
  NO_DEFAULT_PATH)
if(GPIPM_DDS_SECURITY_PLUGIN_DIR)
  target_compile_definitions(gpipm_runtime PRIVATE GPIPM_DDS_SECURITY_PLUGIN_DIR="${GPIPM_DDS_SECURITY_PLUGIN_DIR}")
else()
  message(WARNING "Cyclone DDS security plugins not found: DDS Security will be unavailable")
endif()

# The workspace's DDS configuration (config/cyclonedds.xml at the root) is installed with the runtime,
# which uses it by default.
# Each profile is one file: cyclonedds.xml (loopback, the default) and cyclonedds_network.xml (several hosts).
set(GPIPM_DDS_CONFIG "${CMAKE_CURRENT_SOURCE_DIR}/../../config/cyclonedds.xml")
set(GPIPM_DDS_PROFILES "${GPIPM_DDS_CONFIG}" "${CMAKE_CURRENT_SOURCE_DIR}/../../config/cyclonedds_network.xml")
foreach(f IN LISTS GPIPM_DDS_PROFILES)
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "missing ${f}")
  endif()
endforeach()

install(TARGETS gpipm_runtime EXPORT gpipm_runtimeTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
install(FILES ${GPIPM_DDS_PROFILES} DESTINATION share/gpipm_runtime)
gpipm_install_config(EXTRAS cmake/gpipm_runtime-extras.cmake)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(cmake/gpipm_runtime-extras.cmake)
  set(GPIPM_TEST_DOMAIN_BASE 100)
  set(GPIPM_RUNTIME_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  file(GLOB runtime_tests CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(t IN LISTS runtime_tests)
    get_filename_component(name ${t} NAME_WE)
    gpipm_add_gtest(${name} ${t} LIBS gpipm_runtime yaml-cpp
      ENV "GPIPM_TEST_DATA=${GPIPM_RUNTIME_TEST_DATA};GPIPM_DDS_CONFIG=${GPIPM_DDS_CONFIG}")
    target_compile_definitions(${name} PRIVATE GPIPM_TEST_DATA_DIR="${GPIPM_RUNTIME_TEST_DATA}")
  endforeach()
endif()
