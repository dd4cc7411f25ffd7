cmake_minimum_required(VERSION 3.16)
project(gpipm_interfaces VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)

find_package(CycloneDDS REQUIRED)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GPIPM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python used to run the C++ generator")
set(generator ${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_cpp.py)

# One message per file; the file name is the type name.
set(message_names
  Time Duration Header String
  PointField PointCloud2 Image RegionOfInterest CameraInfo
  Vector3 Point Quaternion Pose Transform TransformStamped TFMessage JointState Clock Log
  ParameterValue Parameter ParameterDescriptor
  RequestHeader
  LoadNodeRequest LoadNodeReply UnloadNodeRequest UnloadNodeReply ListNodesRequest ListNodesReply
  ListParametersRequest ListParametersReply GetParametersRequest GetParametersReply
  Plane BoundingBox3D StageTiming SegmentedObject SegmentedObjects
  ObjectDescriptor ObjectDescriptors ClassHypothesis ClassHypotheses
  ObjectTrack SceneState SortingAction ActionResult CycleReport
)

# The IDL files #include "gpipm_interfaces/msg/X.idl", so they are staged under that path in the
# build tree; idlc's -b then recreates gpipm_interfaces/msg/ for the generated C files.
set(idl_root ${CMAKE_CURRENT_BINARY_DIR}/idl)
set(idl_sources "")
set(staged_idl "")
foreach(name IN LISTS message_names)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/msg/${name}.idl)
  set(staged ${idl_root}/gpipm_interfaces/msg/${name}.idl)
  configure_file(${source} ${staged} COPYONLY)
  list(APPEND idl_sources ${source})
  list(APPEND staged_idl ${staged})
endforeach()

# C types. case-sensitive: ROS names such as PointField::INT8, String and Clock.clock differ
# from IDL keywords (or their struct) only in case.
idlc_generate(TARGET gpipm_interfaces_c_types
  FILES ${staged_idl}
  BASE_DIR ${idl_root}
  INCLUDES ${idl_root}
  FEATURES case-sensitive
  DEFAULT_EXTENSIBILITY final)
get_target_property(c_type_sources gpipm_interfaces_c_types INTERFACE_SOURCES)
list(FILTER c_type_sources INCLUDE REGEX "\\.c$")
set(c_type_headers "")
foreach(name IN LISTS message_names)
  list(APPEND c_type_headers ${CMAKE_CURRENT_BINARY_DIR}/gpipm_interfaces/msg/${name}.h)
endforeach()

# C++ layer. The output list comes from the generator itself (it also checks the IDL early).
set(cpp_root ${CMAKE_CURRENT_BINARY_DIR}/cpp)
execute_process(
  COMMAND ${GPIPM_PYTHON} ${generator} --include-dir ${idl_root} --output-dir ${cpp_root}
          --print-outputs ${staged_idl}
  OUTPUT_VARIABLE cpp_outputs
  ERROR_VARIABLE generator_errors
  RESULT_VARIABLE generator_result)
if(NOT generator_result EQUAL 0)
  message(FATAL_ERROR "generate_cpp.py rejected the IDL:\n${generator_errors}")
endif()
string(STRIP "${cpp_outputs}" cpp_outputs)
string(REPLACE "\n" ";" cpp_outputs "${cpp_outputs}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${generator})
add_custom_command(
  OUTPUT ${cpp_outputs}
  COMMAND ${GPIPM_PYTHON} ${generator} --include-dir ${idl_root} --output-dir ${cpp_root}
          ${staged_idl}
  DEPENDS ${generator} ${staged_idl}
  COMMENT "Generating the gpipm_interfaces C++ layer"
  VERBATIM)
set(cpp_headers ${cpp_outputs})
list(FILTER cpp_headers INCLUDE REGEX "\\.hpp$")
set(cpp_sources ${cpp_outputs})
list(FILTER cpp_sources INCLUDE REGEX "\\.cpp$")

add_library(gpipm_interfaces SHARED
  src/c_conversion.cpp
  src/cdr_reader.cpp
  src/yaml_writer.cpp
  ${cpp_sources}
  ${c_type_sources})
add_dependencies(gpipm_interfaces gpipm_interfaces_c_types_generate)
set_target_properties(gpipm_interfaces PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gpipm_interfaces PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${cpp_root}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gpipm_interfaces PUBLIC CycloneDDS::ddsc)
target_compile_features(gpipm_interfaces PUBLIC cxx_std_17)
target_compile_options(gpipm_interfaces PRIVATE -Wall -Wextra -Wpedantic)

install(TARGETS gpipm_interfaces EXPORT gpipm_interfacesTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${cpp_root}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${c_type_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gpipm_interfaces/msg)
install(FILES ${idl_sources} DESTINATION ${CMAKE_INSTALL_DATADIR}/gpipm_interfaces/idl/gpipm_interfaces/msg)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/gpipm_interfaces)

set(config_dir ${CMAKE_INSTALL_DATADIR}/gpipm_interfaces/cmake)
install(EXPORT gpipm_interfacesTargets
  NAMESPACE gpipm_interfaces::
  DESTINATION ${config_dir})
configure_package_config_file(cmake/gpipm_interfacesConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gpipm_interfacesConfig.cmake
  INSTALL_DESTINATION ${config_dir}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gpipm_interfacesConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/gpipm_interfacesConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/gpipm_interfacesConfigVersion.cmake
  DESTINATION ${config_dir})

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
