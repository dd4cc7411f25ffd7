<?xml version="1.0"?>
<package format="3">
  <name>gpipm_perception</name>
  <version>0.1.0</version>
  <description>Perception library and components: table and object segmentation, FPFH bag-of-words description, cloud I/O; gpipm segment and gpipm learn dataset.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>gpipm_interfaces</depend>
  <depend>gpipm_runtime</depend>
  <depend>gpipm_bag</depend>
  <depend>gpipm_viz</depend>
  <depend>libcli11-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <depend>libpcl-dev</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>libfmt-dev</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
