cmake_minimum_required(VERSION 3.16)
project(gpipm_viz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian 12: PCL's config loads VTK, whose VTK::mpi target links MPI::MPI_C without finding MPI. We use no VTK;
# an empty stand-in target lets the configuration load without installing an MPI implementation.
find_package(MPI QUIET COMPONENTS C)
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(PCL 1.12 REQUIRED COMPONENTS common io)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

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
install(EXPORT gpipm_vizTargets NAMESPACE gpipm_viz:: DESTINATION share/gpipm_viz/cmake)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/gpipm_vizConfig.cmake"
"include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
find_package(MPI QUIET COMPONENTS C)
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_dependency(PCL 1.12 COMPONENTS common io)
find_dependency(OpenCV COMPONENTS core imgproc imgcodecs)
include(\"\${CMAKE_CURRENT_LIST_DIR}/gpipm_vizTargets.cmake\")
")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/gpipm_vizConfig.cmake" DESTINATION share/gpipm_viz/cmake)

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
