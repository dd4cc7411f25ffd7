<?xml version="1.0"?>
<package format="3">
  <name>gpipm_sorting</name>
  <version>0.1.0</version>
  <description>Interactive sorting (thesis chapter 5): policies (gp_ipm, svm, greedy, random), sorting sessions over
    the simulated table, their evaluation, and the SortingCoordinator and SceneModel components.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>gpipm_interfaces</depend>
  <depend>gpipm_runtime</depend>
  <depend>gpipm_perception</depend>
  <depend>gpipm_learning</depend>
  <depend>gpipm_sim</depend>
  <depend>gpipm_scene</depend>
  <depend>gpipm_bag</depend>
  <depend>gpipm_viz</depend>
  <build_depend>libcli11-dev</build_depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
