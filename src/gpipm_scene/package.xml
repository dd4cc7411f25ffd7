<?xml version="1.0"?>
<package format="3">
  <name>gpipm_scene</name>
  <version>0.1.0</version>
  <description>Scene model: an OctoMap of the workspace updated from each observation (free space by ray casting from the sensor origin) and a registry of object tracks on top of it, with fused class beliefs and a status per object (present, investigating, removed, moved, vanished). No DDS.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>liboctomap-dev</depend>
  <test_depend>gtest</test_depend>
  <!-- the tests render worlds with the simulator and segment them by ground-truth object ids -->
  <test_depend>gpipm_sim</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
