cmake_minimum_required(VERSION 3.16)
project(gpipm_calibration LANGUAGES CXX)

find_package(gpipm_cmake REQUIRED)  # gpipm_package(), gpipm_public_dependency(), gpipm_install_config()
gpipm_package()

gpipm_public_dependency(OpenCV COMPONENTS core imgproc imgcodecs calib3d OPTIONAL_COMPONENTS aruco)
gpipm_public_dependency(Eigen3 3.3 NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
# AprilTag (eye-to-hand target): optional, Debian's libapriltag-dev ships a pkg-config file.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(APRILTAG QUIET IMPORTED_TARGET apriltag)
endif()

# The whole calibration is one plain library: no DDS, so it can be built and tested alone.
add_library(gpipm_calibration SHARED
  src/calibration_target.cpp
  src/target_views.cpp
  src/corner_refinement.cpp
  src/view_rejection.cpp
  src/nearest_name.cpp
  src/camera_info.cpp
  src/camera_info_yaml.cpp
  src/intrinsic_calibration.cpp
  src/rigid_transform.cpp
  src/stereo_calibration.cpp
  src/stereo_evaluation.cpp
  src/error_table.cpp
  src/error_plot.cpp
  src/pose_conversions.cpp
  src/handeye_dataset.cpp
  src/visp_dataset.cpp
  src/handeye_motions.cpp
  src/handeye_linear.cpp
  src/handeye_cost_functions.cpp
  src/handeye_problem.cpp
  src/solver_options.cpp
  src/handeye_refinement.cpp
  src/handeye_view_rejection.cpp
  src/handeye_pose_direction.cpp
  src/handeye_calibration.cpp
  src/handeye_synthetic.cpp
  src/handeye_observations.cpp
  src/handeye_evaluation.cpp
  src/apriltag_detector.cpp
  src/pan_tilt_head.cpp
  src/pan_tilt_calibration.cpp
  src/pan_tilt_synthetic.cpp)
target_include_directories(gpipm_calibration PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# The error plots are written by gpipm_viz's one PNG writer.
find_package(gpipm_viz REQUIRED)
target_link_libraries(gpipm_calibration PUBLIC ${OpenCV_LIBS} Eigen3::Eigen PRIVATE Ceres::ceres yaml-cpp gpipm_viz::gpipm_viz)
target_include_directories(gpipm_calibration SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
if(OpenCV_aruco_FOUND)
  target_compile_definitions(gpipm_calibration PRIVATE GPIPM_CALIBRATION_HAVE_ARUCO)
endif()
if(APRILTAG_FOUND)
  target_compile_definitions(gpipm_calibration PRIVATE GPIPM_CALIBRATION_HAVE_APRILTAG)
  target_link_libraries(gpipm_calibration PRIVATE PkgConfig::APRILTAG)
else()
  message(STATUS "gpipm_calibration: apriltag not found; AprilTag targets are not supported")
endif()

find_package(CLI11 CONFIG REQUIRED)
add_executable(gpipm-calibrate tools/gpipm_calibrate.cpp)
target_link_libraries(gpipm-calibrate PRIVATE gpipm_calibration CLI11::CLI11)

install(TARGETS gpipm_calibration EXPORT gpipm_calibrationTargets LIBRARY DESTINATION lib)
gpipm_install_config()
install(TARGETS gpipm-calibrate RUNTIME DESTINATION lib/gpipm_calibration)
install(DIRECTORY include/ DESTINATION include)

# The component (CameraExtrinsics): the calibrated extrinsics on /tf and /tf_static. Needs the workspace runtime;
# without it the library and the command still build alone.
find_package(gpipm_runtime QUIET)
find_package(gpipm_interfaces QUIET)
if(gpipm_runtime_FOUND AND gpipm_interfaces_FOUND)
  add_library(gpipm_calibration_components SHARED src/components/camera_extrinsics.cpp)
  target_link_libraries(gpipm_calibration_components PRIVATE gpipm_calibration gpipm_runtime::gpipm_runtime
    gpipm_interfaces::gpipm_interfaces)
  gpipm_register_component(gpipm_calibration_components "gpipm_calibration::CameraExtrinsics")
  install(TARGETS gpipm_calibration_components LIBRARY DESTINATION lib)
  if(BUILD_TESTING)
    # Over DDS: its own domains (ids from 175), away from the other packages' tests.
    find_package(GTest REQUIRED)
    set(GPIPM_TEST_DOMAIN_BASE 190)
    gpipm_add_gtest(test_camera_extrinsics test/test_camera_extrinsics.cpp LIBS gpipm_calibration
      gpipm_runtime::gpipm_runtime gpipm_interfaces::gpipm_interfaces TIMEOUT 120)
    target_compile_definitions(test_camera_extrinsics PRIVATE
      GPIPM_CAMERA_EXTRINSICS_LIBRARY="$<TARGET_FILE:gpipm_calibration_components>")
    add_dependencies(test_camera_extrinsics gpipm_calibration_components)
  endif()
else()
  message(STATUS "gpipm_calibration: gpipm_runtime or gpipm_interfaces not found; the CameraExtrinsics component is not built")
endif()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Default data folder: the workspace's ../shared/data; GPIPM_DATA overrides it at run time.
  get_filename_component(GPIPM_CALIBRATION_DEFAULT_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data" ABSOLUTE)
  foreach(name test_camera_info_yaml test_intrinsic test_stereo test_handeye test_handeye_synthetic test_cli
      test_pan_tilt_head test_error_plot)
    add_executable(${name} test/${name}.cpp)
    target_compile_definitions(${name} PRIVATE GPIPM_CALIBRATION_DEFAULT_DATA="${GPIPM_CALIBRATION_DEFAULT_DATA}"
      GPIPM_CALIBRATE_EXE="$<TARGET_FILE:gpipm-calibrate>")
    target_link_libraries(${name} PRIVATE gpipm_calibration gpipm_viz::gpipm_viz GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endforeach()
endif()
