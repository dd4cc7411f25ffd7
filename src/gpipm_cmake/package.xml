<?xml version="1.0"?>
<package format="3">
  <name>gpipm_cmake</name>
  <version>0.1.0</version>
  <description>The CMake functions every gpipm package uses: the common compile settings, public dependencies found once and written into the package's installed config, PCL's VTK/MPI work-around in one place. Like ament_cmake, a build tool only: nothing is compiled.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <export><build_type>cmake</build_type></export>
</package>
