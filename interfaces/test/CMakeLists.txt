find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(gpipm_interfaces_tests
  cdr_reader_test.cpp
  constants_test.cpp
  type_registry_test.cpp
  yaml_test.cpp
  generator_errors_test.cpp
  test_messages.cpp
  test_support.cpp)
target_link_libraries(gpipm_interfaces_tests PRIVATE gpipm_interfaces gpipm_idl_model GTest::gtest_main)
target_compile_options(gpipm_interfaces_tests PRIVATE -Wall -Wextra -Wpedantic)
add_dependencies(gpipm_interfaces_tests gpipm_idlc_cpp)
target_compile_definitions(gpipm_interfaces_tests PRIVATE
  GPIPM_TEST_IDLC="${GPIPM_IDLC}"
  GPIPM_TEST_PLUGIN="$<TARGET_FILE:gpipm_idlc_cpp>")
gtest_discover_tests(gpipm_interfaces_tests DISCOVERY_TIMEOUT 30)
