cmake_minimum_required(VERSION 3.16)
project(gpipm_perception LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

gpipm_public_dependency(gpipm_interfaces)
gpipm_public_dependency(gpipm_runtime)
gpipm_public_dependency(Eigen3 3.3 NO_MODULE)
gpipm_public_dependency(PCL 1.12 COMPONENTS common io features filters kdtree search segmentation sample_consensus
  surface)
gpipm_public_dependency(OpenCV COMPONENTS core imgproc imgcodecs)
# PCL's *OMP estimators are templates compiled here: without OpenMP they run on one thread.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)

# The algorithms: no DDS here, testable alone.
add_library(gpipm_perception SHARED
  src/cloud_io.cpp
  src/synthetic_tabletop.cpp
  src/pcl_conversion.cpp
  src/table_segmenter.cpp
  src/convexity_split.cpp
  src/oriented_box.cpp
  src/fpfh_features.cpp
  src/codebook.cpp
  src/descriptor_csv.cpp
  src/bag_of_words.cpp
  src/segmentation_image.cpp
  src/segmentation_score.cpp
  src/surface_edge_segmentation.cpp
  src/grid_search.cpp)
target_include_directories(gpipm_perception PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# PCL and OpenCV types appear in the public headers (clouds, indices, cv::Mat), so users get them too.
target_include_directories(gpipm_perception SYSTEM PUBLIC ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(gpipm_perception PUBLIC ${PCL_DEFINITIONS})
target_link_libraries(gpipm_perception PUBLIC gpipm_interfaces::gpipm_interfaces Eigen3::Eigen
  ${PCL_LIBRARIES} ${OpenCV_LIBS} PRIVATE OpenMP::OpenMP_CXX fmt::fmt)

# The components: thin adapters from messages to the library.
add_library(gpipm_perception_components SHARED
  src/components/cloud_monitor.cpp
  src/components/pcd_publisher.cpp)
target_link_libraries(gpipm_perception_components PRIVATE gpipm_perception gpipm_runtime::gpipm_runtime)
gpipm_register_component(gpipm_perception_components
  "gpipm_perception::PcdPublisher"
  "gpipm_perception::CloudMonitor")

install(TARGETS gpipm_perception EXPORT gpipm_perceptionTargets LIBRARY DESTINATION lib)
install(TARGETS gpipm_perception_components LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
# find_package(gpipm_perception) gives gpipm_perception::gpipm_perception (the simulation's tests use it).
gpipm_install_config()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  set(GPIPM_TEST_DOMAIN_BASE 150)
  gpipm_add_gtest(test_cloud_io test/test_cloud_io.cpp LIBS gpipm_perception)
  gpipm_add_gtest(test_pcl_conversion test/test_pcl_conversion.cpp LIBS gpipm_perception)
  gpipm_add_gtest(test_table_segmenter test/test_table_segmenter.cpp LIBS gpipm_perception TIMEOUT 300)
  gpipm_add_gtest(test_description test/test_description.cpp LIBS gpipm_perception TIMEOUT 300)
  find_package(gpipm_viz REQUIRED)
  gpipm_add_gtest(test_segmentation_image test/test_segmentation_image.cpp LIBS gpipm_perception gpipm_viz::gpipm_viz)
  gpipm_add_gtest(test_surface_edges test/test_surface_edges.cpp LIBS gpipm_perception)
endif()

# The segmentation and description components and the `gpipm segment` command.
include(cmake/components_and_command.cmake)
