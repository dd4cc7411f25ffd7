<?xml version="1.0"?>
<package format="3">
  <name>gpipm_sim</name>
  <version>0.1.0</version>
  <description>Simulation library: parametric household meshes, PLY/OBJ mesh files, stable resting poses, tabletop worlds, a virtual RGB-D camera with a Kinect noise model, and a simulated operator. No DDS.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>gpipm_interfaces</depend>
  <depend>gpipm_runtime</depend>
  <depend>gpipm_perception</depend>
  <depend>yaml-cpp</depend>
  <depend>gpipm_viz</depend>
  <depend>libcli11-dev</depend>
  <test_depend>gtest</test_depend>
  <!-- optional: the segmentation test on rendered worlds is built only when these are found -->
  <test_depend>libpcl-dev</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
