<?xml version="1.0"?>
<package format="3">
  <name>gpipm_container</name>
  <version>0.1.0</version>
  <description>Component containers (single-threaded, multi-threaded, isolated) and the launcher.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>gpipm_runtime</depend>
  <depend>yaml-cpp</depend>
  <build_depend>libcli11-dev</build_depend>
  <depend>libfmt-dev</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
