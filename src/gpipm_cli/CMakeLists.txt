cmake_minimum_required(VERSION 3.16)
project(gpipm_cli LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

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
