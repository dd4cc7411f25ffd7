<?xml version="1.0"?>
<package format="3">
  <name>gpipm_system_tests</name>
  <version>0.1.0</version>
  <description>System tests across real processes: launcher, containers, CLI, discovery at scale, the learning command and component.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>gpipm_container</depend>
  <depend>gpipm_cli</depend>
  <depend>gpipm_bag</depend>
  <depend>gpipm_sim</depend>
  <depend>gpipm_sorting</depend>
  <depend>gpipm_perception</depend>
  <depend>gpipm_learning</depend>
  <depend>gpipm_security</depend>
  <depend>gpipm_scene</depend>
  <depend>gpipm_calibration</depend>
  <depend>gpipm_viz</depend>
  <depend>gpipm_benchmarks</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
