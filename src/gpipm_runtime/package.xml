<?xml version="1.0"?>
<package format="3">
  <name>gpipm_runtime</name>
  <version>0.1.0</version>
  <description>DDS runtime: RAII entities, nodes, publishers and subscriptions with intra-process delivery,
    executors, timers, parameters, logging, request/reply, transforms, clock, component ABI and loader.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>gpipm_interfaces</depend>
  <depend>cyclonedds</depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
