cmake_minimum_required(VERSION 3.16)
project(gpipm_bag LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(gpipm_bag SHARED
  src/compression.cpp
  src/crc32.cpp
  src/data_section_scanner.cpp
  src/mcap_reader.cpp
  src/mcap_records.cpp
  src/mcap_recover.cpp
  src/mcap_writer.cpp
  src/posix_file.cpp
  src/recover_losses.cpp
  src/rosbag2_conventions.cpp
  src/split_bag_writer.cpp
  src/topic_selection.cpp
)
target_include_directories(gpipm_bag PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(gpipm_bag PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB yaml-cpp)

install(TARGETS gpipm_bag EXPORT gpipm_bagTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
gpipm_install_config()

# Recorder and player: the DDS side, kept out of the file library.
gpipm_public_dependency(gpipm_interfaces)
gpipm_public_dependency(gpipm_runtime)
find_package(Git QUIET)
set(GPIPM_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    OUTPUT_VARIABLE rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rev_rc)
  if(rev_rc EQUAL 0 AND rev)
    set(GPIPM_GIT_REVISION "${rev}")
  endif()
endif()
add_library(gpipm_bag_dds SHARED
  src/dds/player.cpp
  src/dds/recorder.cpp
  src/dds/session_metadata.cpp
)
target_link_libraries(gpipm_bag_dds PUBLIC gpipm_bag gpipm_runtime::gpipm_runtime gpipm_interfaces::gpipm_interfaces)
set_source_files_properties(src/dds/session_metadata.cpp PROPERTIES
  COMPILE_DEFINITIONS GPIPM_GIT_REVISION="${GPIPM_GIT_REVISION}")
install(TARGETS gpipm_bag_dds EXPORT gpipm_bagTargets LIBRARY DESTINATION lib)
add_library(gpipm_bag_components SHARED src/components/bag_recorder.cpp)
target_link_libraries(gpipm_bag_components PRIVATE gpipm_bag_dds)
gpipm_register_component(gpipm_bag_components "gpipm_bag::BagRecorder")
install(TARGETS gpipm_bag_components LIBRARY DESTINATION lib)

# `gpipm bag record|play|export|info|recover` (lib/gpipm_bag/gpipm-bag, found by the gpipm command).
add_executable(gpipm-bag src/cli/bag_main.cpp src/cli/info_json.cpp src/cli/record_command.cpp src/cli/play_command.cpp)
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(gpipm-bag PRIVATE gpipm_bag_dds nlohmann_json::nlohmann_json)
install(TARGETS gpipm-bag DESTINATION lib/gpipm_bag)
# The independent peers (npm: @mcap/core, Foxglove's ROS 2 message libraries) and the scripts that drive them, for
# the interoperability tests of this package and of gpipm_system_tests; `./run test` runs `npm ci` here.
install(FILES test/interop/package.json test/interop/package-lock.json test/interop/read_with_mcap_core.cjs
              test/interop/read_mcap.mjs test/interop/golden_cdr.mjs
        DESTINATION share/gpipm_bag/interop)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(name test_crc32 test_mcap_round_trip test_mcap_bad_input test_mcap_recover)
    add_executable(${name} test/${name}.cpp)
    target_link_libraries(${name} PRIVATE gpipm_bag GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)
  endforeach()
  # The independent reader: package.json and the lock file are copied to the build tree, where the test runs
  # `npm ci` once (node_modules stays there, out of the source tree).
  set(interop_dir ${CMAKE_CURRENT_BINARY_DIR}/interop)
  foreach(f package.json package-lock.json read_with_mcap_core.cjs read_mcap.mjs golden_cdr.mjs)
    configure_file(test/interop/${f} ${interop_dir}/${f} COPYONLY)
  endforeach()
  add_executable(test_mcap_interop test/test_mcap_interop.cpp)
  target_link_libraries(test_mcap_interop PRIVATE gpipm_bag GTest::gtest_main)
  target_compile_definitions(test_mcap_interop PRIVATE GPIPM_BAG_INTEROP_DIR="${interop_dir}")
  gtest_discover_tests(test_mcap_interop DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
  # Real rosbag2 recordings (../shared/data/ros2; GPIPM_DATA overrides the folder) through info and export.
  get_filename_component(GPIPM_BAG_DEFAULT_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data" ABSOLUTE)
  add_executable(test_rosbag2_recordings test/test_rosbag2_recordings.cpp)
  target_link_libraries(test_rosbag2_recordings PRIVATE gpipm_bag nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(test_rosbag2_recordings PRIVATE GPIPM_BAG_COMMAND="$<TARGET_FILE:gpipm-bag>"
                             GPIPM_BAG_DEFAULT_DATA="${GPIPM_BAG_DEFAULT_DATA}")
  gtest_discover_tests(test_rosbag2_recordings DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
  add_executable(test_bag_command test/test_bag_command.cpp)
  target_link_libraries(test_bag_command PRIVATE gpipm_bag nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(test_bag_command PRIVATE GPIPM_BAG_COMMAND="$<TARGET_FILE:gpipm-bag>")
  gtest_discover_tests(test_bag_command DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

  # The reader's libFuzzer target. libFuzzer ships with clang, so when the workspace builds with another
  # compiler, clang++ (if installed) compiles it directly from the file library's sources, which then carry
  # the fuzzer's instrumentation. A bounded run from a seed corpus of valid files is a test; bench/bag/
  # fuzz_run.sh runs it longer.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(fuzz_cxx ${CMAKE_CXX_COMPILER})
  else()
    find_program(fuzz_cxx NAMES clang++ clang++-14)
  endif()
  if(fuzz_cxx)
    set(fuzz_sources src/compression.cpp src/crc32.cpp src/data_section_scanner.cpp src/mcap_reader.cpp
      src/mcap_records.cpp src/mcap_recover.cpp src/mcap_writer.cpp src/posix_file.cpp src/recover_losses.cpp test/fuzz_mcap_reader.cpp)
    list(TRANSFORM fuzz_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
    set(fuzz_exe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_mcap_reader)
    add_custom_command(OUTPUT ${fuzz_exe}
      COMMAND ${fuzz_cxx} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -I${CMAKE_CURRENT_SOURCE_DIR}/include
              ${fuzz_sources} -o ${fuzz_exe} -lzstd -llz4 -lz
      DEPENDS ${fuzz_sources} VERBATIM COMMENT "Building the MCAP reader's libFuzzer target with ${fuzz_cxx}")
    add_custom_target(gpipm_bag_fuzzer ALL DEPENDS ${fuzz_exe})  # not the file's name: make would see a cycle
    install(PROGRAMS ${fuzz_exe} DESTINATION lib/gpipm_bag)
    add_executable(make_fuzz_seeds test/make_fuzz_seeds.cpp)
    target_link_libraries(make_fuzz_seeds PRIVATE gpipm_bag)
    install(TARGETS make_fuzz_seeds DESTINATION lib/gpipm_bag)
    set(fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
    add_test(NAME fuzz_mcap_reader_seeds COMMAND make_fuzz_seeds ${fuzz_corpus})
    set_tests_properties(fuzz_mcap_reader_seeds PROPERTIES FIXTURES_SETUP fuzz_corpus)
    add_test(NAME fuzz_mcap_reader_bounded
      COMMAND ${fuzz_exe} ${fuzz_corpus} -max_total_time=30 -max_len=65536 -rss_limit_mb=2048 -print_final_stats=1)
    set_tests_properties(fuzz_mcap_reader_bounded PROPERTIES FIXTURES_REQUIRED fuzz_corpus TIMEOUT 180)
  else()
    message(STATUS "gpipm_bag: no clang++, so no libFuzzer target for the MCAP reader")
  endif()
endif()

# System tests of the recorder and player: real processes over DDS.
if(BUILD_TESTING)
  add_executable(bag_test_publisher test/bag_test_publisher.cpp)
  target_link_libraries(bag_test_publisher PRIVATE gpipm_runtime::gpipm_runtime gpipm_interfaces::gpipm_interfaces)
  add_executable(bag_test_subscriber test/bag_test_subscriber.cpp)
  target_link_libraries(bag_test_subscriber PRIVATE gpipm_runtime::gpipm_runtime gpipm_interfaces::gpipm_interfaces)
  # Installed beside gpipm-bag, where the system tests (test/src/test_bag_system.cpp) find them.
  install(TARGETS bag_test_publisher bag_test_subscriber DESTINATION lib/gpipm_bag)
  # Ctrl-C during a recording: a real recorder process and a real publisher.
  add_executable(test_bag_record_stop test/test_bag_record_stop.cpp)
  target_link_libraries(test_bag_record_stop PRIVATE gpipm_bag GTest::gtest_main)
  target_compile_definitions(test_bag_record_stop PRIVATE GPIPM_BAG_COMMAND="$<TARGET_FILE:gpipm-bag>"
                             BAG_TEST_PUBLISHER="$<TARGET_FILE:bag_test_publisher>")
  gtest_discover_tests(test_bag_record_stop DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
endif()

# `gpipm bag export`: decoding with the stored schema (after the fuzz target, which must not get these sources).
include(cmake/export.cmake)
