<?xml version="1.0"?>
<package format="3">
  <name>gpipm_calibration</name>
  <version>0.1.0</version>
  <description>Camera calibration library and the gpipm-calibrate command: intrinsic (chessboard, circle grids, ChArUco), stereo with rectification and triangulation, hand-eye (eye-in-hand, eye-to-hand) with linear initialisation and a Ceres refinement, 3D error evaluation in millimetres, and pan/tilt head kinematics (library: no DDS); the CameraExtrinsics component publishes the calibrated extrinsics on /tf and /tf_static.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>libopencv-dev</depend>
  <depend>libopencv-contrib-dev</depend>
  <depend>eigen</depend>
  <depend>libceres-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>libapriltag-dev</depend>
  <depend>gpipm_interfaces</depend>
  <depend>gpipm_runtime</depend>
  <depend>gpipm_viz</depend>
  <build_depend>libcli11-dev</build_depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
