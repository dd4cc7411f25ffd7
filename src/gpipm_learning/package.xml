<?xml version="1.0"?>
<package format="3">
  <name>gpipm_learning</name>
  <version>0.1.0</version>
  <description>Multi-class Gaussian process classification with the Laplace approximation (softmax likelihood,
    shared RBF kernel), hyper-parameter optimisation, data sets, standardisation and model files.</description>
  <maintainer email="dev@gpipm.invalid">gpipm developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>gpipm_cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>zlib</depend>
  <depend>libopenblas-dev</depend>
  <depend>libsvm-dev</depend>
  <depend>libopencv-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <depend>libcli11-dev</depend>
  <depend>libfmt-dev</depend>
  <depend>gpipm_runtime</depend>
  <depend>gpipm_interfaces</depend>
  <depend>gpipm_viz</depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-sklearn</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
