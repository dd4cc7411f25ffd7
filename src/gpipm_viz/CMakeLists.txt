cmake_minimum_required(VERSION 3.16)
project(gpipm_viz LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

gpipm_public_dependency(Eigen3 3.3 NO_MODULE)
gpipm_public_dependency(PCL 1.12 COMPONENTS common io)
gpipm_public_dependency(OpenCV COMPONENTS core imgproc imgcodecs)

# Palette, semantic colouring of clouds and their PCD/PNG pictures: no DDS, testable alone.
add_library(gpipm_viz SHARED
  src/category_palette.cpp
  src/semantic_cloud.cpp
  src/semantic_image.cpp
  src/png_file.cpp
  src/index_check.cpp
  src/write_failure.cpp)
target_include_directories(gpipm_viz PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# PCL clouds, Eigen vectors and cv::Mat appear in the public headers, so users get them too.
target_include_directories(gpipm_viz SYSTEM PUBLIC ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(gpipm_viz PUBLIC ${PCL_DEFINITIONS})
find_package(fmt REQUIRED)
target_link_libraries(gpipm_viz PUBLIC Eigen3::Eigen ${PCL_LIBRARIES} ${OpenCV_LIBS} PRIVATE fmt::fmt)
install(TARGETS gpipm_viz EXPORT gpipm_vizTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
gpipm_install_config()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(name test_viz test_png_file)
    add_executable(${name} test/${name}.cpp)
    target_link_libraries(${name} PRIVATE gpipm_viz GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
  endforeach()
endif()
