<?xml version="1.0"?>
<package format="3">
  <name>gpipm_benchmarks</name>
  <version>0.1.0</version>
  <description>Benchmarks of gpipm: transport latency and throughput (intra- and inter-process) compared with
    Cyclone DDS's ddsperf.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>gpipm_runtime</depend>
  <depend>gpipm_learning</depend>
  <depend>gpipm_bag</depend>
  <depend>gpipm_perception</depend>
  <depend>gpipm_viz</depend>
  <depend>gpipm_sim</depend>
  <depend>gpipm_container</depend>
  <depend>gpipm_cli</depend>
  <depend>gpipm_sorting</depend>
  <exec_depend>cyclonedds-tools</exec_depend>
  <export><build_type>cmake</build_type></export>
</package>
