<?xml version="1.0"?>
<package format="3">
  <name>gpipm_viz</name>
  <version>0.1.0</version>
  <description>Pictures of what the robot believes: point clouds coloured by predicted category with a fixed,
    documented palette, written as PCD and as labelled PNG renders. A plain library, no DDS.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>libpcl-dev</depend>
  <depend>libopencv-dev</depend>
  <depend>libfmt-dev</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
