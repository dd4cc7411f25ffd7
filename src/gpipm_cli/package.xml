<?xml version="1.0"?>
<package format="3">
  <name>gpipm_cli</name>
  <version>0.1.0</version>
  <description>The gpipm command: launch, component, topic, param.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>gpipm_container</depend>
  <test_depend>gpipm_runtime</test_depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
