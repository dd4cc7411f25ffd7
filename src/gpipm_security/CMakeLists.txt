cmake_minimum_required(VERSION 3.16)
project(gpipm_security LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

gpipm_public_dependency(gpipm_runtime)
find_package(OpenSSL 3 REQUIRED)

# Keystores (CA, governance, enclaves) with OpenSSL; no DDS here, only the layout the runtime reads.
add_library(gpipm_security SHARED src/certificates.cpp src/keystore.cpp)
target_include_directories(gpipm_security PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(gpipm_security PUBLIC gpipm_runtime::gpipm_runtime PRIVATE OpenSSL::Crypto)

find_package(CLI11 CONFIG REQUIRED)
add_executable(gpipm-security tools/gpipm_security.cpp)
target_link_libraries(gpipm-security PRIVATE gpipm_security CLI11::CLI11)

install(TARGETS gpipm_security EXPORT gpipm_securityTargets LIBRARY DESTINATION lib)
install(TARGETS gpipm-security DESTINATION lib/gpipm_security)
install(DIRECTORY include/ DESTINATION include)
gpipm_install_config()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  set(GPIPM_TEST_DOMAIN_BASE 228)
  gpipm_add_gtest(test_keystore test/test_keystore.cpp LIBS gpipm_security OpenSSL::Crypto)
  target_include_directories(test_keystore PRIVATE src)
  add_executable(security_probe test/security_probe.cpp)
  target_link_libraries(security_probe PRIVATE gpipm_runtime::gpipm_runtime)
  gpipm_add_gtest(test_secure_participants test/test_secure_participants.cpp LIBS gpipm_security TIMEOUT 180)
  target_compile_definitions(test_secure_participants PRIVATE SECURITY_PROBE="$<TARGET_FILE:security_probe>")
  add_dependencies(test_secure_participants security_probe)
endif()

# `gpipm security` as a process: every command has --help.
if(BUILD_TESTING)
  gpipm_add_command_test(test_security_command gpipm-security GPIPM_SECURITY_EXE TIMEOUT 60)
endif()
