# The functions every gpipm package calls (find_package(gpipm_cmake REQUIRED) first):
#
#   gpipm_package()                       the common settings: C++17, PIC, warnings, a build type
#   gpipm_public_dependency(<find_package arguments>)
#                                         find_package(... REQUIRED) now, and find_dependency(...) in the
#                                         installed config, so a package names a public dependency once
#   gpipm_find_pcl(<find_package arguments>)
#                                         find_package(PCL ...) with Debian 12's VTK/MPI work-around
#   gpipm_install_config([EXTRAS f.cmake ...])
#                                         writes and installs share/<pkg>/cmake/<pkg>Config.cmake: the public
#                                         dependencies, the exported targets (install(TARGETS ... EXPORT
#                                         <pkg>Targets)) and the extras, included last
#
# Private dependencies (tests, tools, libraries linked PRIVATE) stay plain find_package calls.

macro(gpipm_package)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Optimised, without debug information unless asked for (-DCMAKE_BUILD_TYPE=RelWithDebInfo or Debug): the
  # debug information of the Eigen, PCL and OpenCV templates was a third of the compile time.
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  # -O2 as RelWithDebInfo had it (the same code and numbers as before), not CMake's -O3, which compiles slower.
  if(CMAKE_CXX_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
    set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
  endif()
  if(CMAKE_C_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
    set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")
  endif()
  add_compile_options(-Wall -Wextra -Wpedantic)
endmacro()

# Debian 12: PCL's config loads VTK, whose VTK::mpi target links MPI::MPI_C without finding MPI. We use no VTK; an
# empty stand-in target lets the configuration load without installing an MPI implementation.
set(_gpipm_mpi_stand_in [=[
find_package(MPI QUIET COMPONENTS C)
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
]=])

# find_package(PCL <arguments>) with that stand-in first (for a private or optional use of PCL).
macro(gpipm_find_pcl)
  cmake_language(EVAL CODE "${_gpipm_mpi_stand_in}")
  find_package(PCL ${ARGN})
endmacro()

macro(gpipm_public_dependency name)
  if("${name}" STREQUAL "PCL")
    gpipm_find_pcl(${ARGN} REQUIRED)
  else()
    find_package(${name} ${ARGN} REQUIRED)
  endif()
  string(REPLACE ";" " " _gpipm_line "${name};${ARGN}")
  set_property(DIRECTORY "${PROJECT_SOURCE_DIR}" APPEND PROPERTY GPIPM_PUBLIC_DEPENDENCIES "${_gpipm_line}")
endmacro()

function(gpipm_install_config)
  cmake_parse_arguments(ARG "" "" "EXTRAS" ${ARGN})
  set(config "# Written by gpipm_install_config (gpipm_cmake): what find_package(${PROJECT_NAME}) loads.\n")
  string(APPEND config "include(CMakeFindDependencyMacro)\n")
  get_property(deps DIRECTORY "${PROJECT_SOURCE_DIR}" PROPERTY GPIPM_PUBLIC_DEPENDENCIES)
  foreach(dep IN LISTS deps)
    if(dep MATCHES "^PCL ")
      string(APPEND config "${_gpipm_mpi_stand_in}")
    endif()
    string(APPEND config "find_dependency(${dep})\n")
  endforeach()
  set(targets "${PROJECT_NAME}Targets")
  install(EXPORT ${targets} NAMESPACE ${PROJECT_NAME}:: DESTINATION share/${PROJECT_NAME}/cmake)
  string(APPEND config "include(\"\${CMAKE_CURRENT_LIST_DIR}/${targets}.cmake\")\n")
  foreach(extra IN LISTS ARG_EXTRAS)
    get_filename_component(extra_name "${extra}" NAME)
    install(FILES "${extra}" DESTINATION share/${PROJECT_NAME}/cmake)
    string(APPEND config "include(\"\${CMAKE_CURRENT_LIST_DIR}/${extra_name}\")\n")
  endforeach()
  set(file "${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}Config.cmake")
  file(WRITE "${file}" "${config}")
  install(FILES "${file}" DESTINATION share/${PROJECT_NAME}/cmake)
endfunction()
