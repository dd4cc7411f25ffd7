<?xml version="1.0"?>
<package format="3">
  <name>gpipm_security</name>
  <version>0.1.0</version>
  <description>DDS Security keystores: a CA, signed governance and per-enclave credentials and permissions (OpenSSL), and `gpipm security`.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>gpipm_runtime</depend>
  <depend>libssl-dev</depend>
  <build_depend>libcli11-dev</build_depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
