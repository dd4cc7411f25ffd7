find_package(GTest REQUIRED)
include(GoogleTest)

if(TARGET CycloneDDS::idlc)
  set(idlc_path $<TARGET_FILE:CycloneDDS::idlc>)
else()
  find_program(idlc_path idlc REQUIRED)
endif()

add_executable(gpipm_interfaces_tests
  cdr_reader_test.cpp
  conversion_test.cpp
  constants_test.cpp
  dds_round_trip_test.cpp
  type_registry_test.cpp
  yaml_test.cpp
  generator_errors_test.cpp
  test_messages.cpp
  test_support.cpp)
target_link_libraries(gpipm_interfaces_tests PRIVATE gpipm_interfaces GTest::gtest_main)
target_compile_options(gpipm_interfaces_tests PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(gpipm_interfaces_tests PRIVATE
  GPIPM_TEST_IDLC="${idlc_path}"
  GPIPM_TEST_PYTHON="${GPIPM_PYTHON}"
  GPIPM_TEST_GENERATOR="${PROJECT_SOURCE_DIR}/cmake/generate_cpp.py"
  GPIPM_TEST_IDL_ROOT="${idl_root}")
# Each test runs in its own DDS domain (never 0) so that parallel runs cannot see each other.
gtest_discover_tests(gpipm_interfaces_tests
  PROPERTIES ENVIRONMENT "GPIPM_DOMAIN_ID=201"
  DISCOVERY_TIMEOUT 30)
