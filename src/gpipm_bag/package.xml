<?xml version="1.0"?>
<package format="3">
  <name>gpipm_bag</name>
  <version>0.1.0</version>
  <description>Sessions on disk: an MCAP writer, reader and recovery tool (zstd, lz4 or uncompressed chunks,
    message and chunk indexes, statistics, metadata, CRC-32 checks), the recorder, player and exporter (`gpipm bag`), and the BagRecorder component.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>
  <depend>gpipm_interfaces</depend>
  <depend>gpipm_runtime</depend>
  <depend>gpipm_viz</depend>
  <depend>libzstd-dev</depend>
  <depend>liblz4-dev</depend>
  <depend>zlib</depend>
  <depend>nlohmann-json3-dev</depend>
  <depend>libfmt-dev</depend>
  <test_depend>libpcl-dev</test_depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
