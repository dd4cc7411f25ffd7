# `gpipm bag export`: omgidl and ros2msg schema parsers, CDR decoder, JSONL/CSV/PCD writers and PNG through
# gpipm_viz (all DDS-free).
# Included from gpipm_bag's CMakeLists.txt after the gpipm_bag target (and gpipm-bag, if it exists)
# is defined; tests are added when BUILD_TESTING is on.
set(_bag_export_root "${CMAKE_CURRENT_LIST_DIR}/..")

target_sources(gpipm_bag PRIVATE
  ${_bag_export_root}/src/export/cdr_decoder.cpp
  ${_bag_export_root}/src/export/json_text.cpp
  ${_bag_export_root}/src/export/media_files.cpp
  ${_bag_export_root}/src/export/message_export.cpp
  ${_bag_export_root}/src/export/message_schema.cpp
  ${_bag_export_root}/src/export/omgidl_schema.cpp
  ${_bag_export_root}/src/export/ros2msg_schema.cpp
)

# omgidl schemas are read by the IDL front end of gpipm_interfaces (libidl; no DDS).
target_link_libraries(gpipm_bag PRIVATE gpipm_interfaces::gpipm_idl_model)

# JSON is written with nlohmann-json.
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(fmt REQUIRED)
target_link_libraries(gpipm_bag PRIVATE nlohmann_json::nlohmann_json fmt::fmt)

# Exported camera images are written by gpipm_viz's one PNG writer (OpenCV).
find_package(gpipm_viz REQUIRED)
target_link_libraries(gpipm_bag PRIVATE gpipm_viz::gpipm_viz)

# The command-line verb; bag_main.cpp calls run_export_command().
find_package(CLI11 CONFIG REQUIRED)
if(TARGET gpipm-bag)
  target_sources(gpipm-bag PRIVATE ${_bag_export_root}/src/cli/export_command.cpp)
  target_link_libraries(gpipm-bag PRIVATE CLI11::CLI11)
endif()

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Real CDR comes from gpipm_interfaces's serializer for our generated types; without gpipm_interfaces those
  # tests are compiled out (they say so when run).
  find_package(gpipm_interfaces QUIET)
  # PCL reads the exported PCD files back independently of our writer.
  gpipm_find_pcl(1.10 QUIET COMPONENTS common io)

  foreach(name test_omgidl_schema test_ros2msg_schema test_cdr_decoder test_bag_export)
    add_executable(${name} ${_bag_export_root}/test/${name}.cpp)
    target_include_directories(${name} PRIVATE ${_bag_export_root}/src)
    target_link_libraries(${name} PRIVATE gpipm_bag GTest::gtest_main)
    if(gpipm_interfaces_FOUND)
      target_link_libraries(${name} PRIVATE gpipm_interfaces::gpipm_interfaces)
      target_compile_definitions(${name} PRIVATE GPIPM_BAG_HAVE_INTERFACES=1)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
  endforeach()
  target_sources(test_bag_export PRIVATE ${_bag_export_root}/src/cli/export_command.cpp)
  target_link_libraries(test_bag_export PRIVATE CLI11::CLI11)
  target_link_libraries(test_bag_export PRIVATE nlohmann_json::nlohmann_json)
  if(PCL_FOUND)
    target_include_directories(test_bag_export SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_link_libraries(test_bag_export PRIVATE ${PCL_LIBRARIES})
    target_compile_definitions(test_bag_export PRIVATE GPIPM_BAG_HAVE_PCL=1)
  endif()
endif()
