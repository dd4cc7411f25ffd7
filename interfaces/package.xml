<?xml version="1.0"?>
<package format="3">
  <name>gpipm_interfaces</name>
  <version>0.1.0</version>
  <description>The messages of gpipm and the ROS 2 standard messages it uses, as IDL in ROS 2's
    packages and names, with a generated DDS-free C++ layer (structs, CDR, YAML, a type registry with the
    rosbag2 schema texts) and the ROS 2 .msg definitions.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>cyclonedds</depend>
  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
