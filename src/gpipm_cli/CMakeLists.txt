cmake_minimum_required(VERSION 3.16)
project(gpipm_cli LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

find_package(gpipm_container REQUIRED)

add_executable(gpipm
  src/args.cpp
  src/component_commands.cpp
  src/launch_command.cpp
  src/main.cpp
  src/node_commands.cpp
  src/param_commands.cpp
  src/topic_commands.cpp
)
target_link_libraries(gpipm PRIVATE gpipm_container::gpipm_container)
install(TARGETS gpipm DESTINATION bin)

include(CTest)
if(BUILD_TESTING)
  find_package(gpipm_runtime REQUIRED)  # gpipm_add_command_test
  # The dispatcher's subcommand rule, against a fake install prefix.
  gpipm_add_command_test(test_subcommands gpipm GPIPM_EXE TIMEOUT 60)
endif()
