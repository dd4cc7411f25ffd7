include("${CMAKE_CURRENT_LIST_DIR}/gpipm_package.cmake")
