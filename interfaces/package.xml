<?xml version="1.0"?>
<package format="3">
  <name>gpipm_interfaces</name>
  <version>0.1.0</version>
  <description>IDL messages of gpipm, their Cyclone DDS C types and a generated C++ layer
    (structs, C conversions, YAML printing, a runtime type registry).</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>python3</build_depend>
  <depend>cyclonedds</depend>
  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
