cmake_minimum_required(VERSION 3.16)
project(gpipm_container LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

gpipm_public_dependency(gpipm_runtime)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)

# The container logic and the launcher, as a library the `gpipm` command and tests link.
add_library(gpipm_container SHARED
  src/child_process.cpp
  src/component_loading.cpp
  src/component_manager.cpp
  src/host_placement.cpp
  src/launch_actions.cpp
  src/launch_description.cpp
  src/launch_fields.cpp
  src/launch_plan_check.cpp
  src/launch_plan_print.cpp
  src/launch_processes.cpp
  src/launcher.cpp
  src/substitution.cpp
  src/supervisor.cpp
)
target_include_directories(gpipm_container PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(gpipm_container PUBLIC gpipm_runtime::gpipm_runtime PRIVATE yaml-cpp fmt::fmt)

# Three container executables, as ROS 2 has: single-threaded, multi-threaded, one thread per component.
foreach(variant IN ITEMS "component_container;0" "component_container_mt;1" "component_container_isolated;2")
  list(GET variant 0 exe)
  list(GET variant 1 threading)
  add_executable(${exe} src/component_container.cpp)
  target_compile_definitions(${exe} PRIVATE GPIPM_CONTAINER_THREADING=${threading})
  target_link_libraries(${exe} PRIVATE gpipm_container CLI11::CLI11)
  install(TARGETS ${exe} DESTINATION lib/gpipm_container)
endforeach()

# Writes a component's declaration file (component_parameters/<Class>.yaml) from what its constructor declares.
add_executable(describe_component src/describe_component.cpp)
target_link_libraries(describe_component PRIVATE gpipm_container CLI11::CLI11)
install(TARGETS describe_component DESTINATION lib/gpipm_container)

install(TARGETS gpipm_container EXPORT gpipm_containerTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
gpipm_install_config()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  set(GPIPM_TEST_DOMAIN_BASE 130)
  set(data "${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  file(GLOB container_tests CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(t IN LISTS container_tests)
    get_filename_component(name ${t} NAME_WE)
    gpipm_add_gtest(${name} ${t} LIBS gpipm_container yaml-cpp ENV "GPIPM_TEST_DATA=${data}")
    target_compile_definitions(${name} PRIVATE GPIPM_TEST_DATA_DIR="${data}")
  endforeach()
  target_compile_definitions(test_describe_component PRIVATE
    GPIPM_DESCRIBE_COMPONENT="$<TARGET_FILE:describe_component>")
  add_dependencies(test_describe_component describe_component)
  target_compile_definitions(test_container_command PRIVATE
    GPIPM_COMPONENT_CONTAINER="$<TARGET_FILE:component_container>")
  add_dependencies(test_container_command component_container)
endif()
