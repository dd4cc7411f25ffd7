cmake_minimum_required(VERSION 3.16)
project(gpipm_cmake NONE)

# Nothing to build: the functions are installed for the other packages' find_package(gpipm_cmake).
install(FILES cmake/gpipm_cmakeConfig.cmake cmake/gpipm_package.cmake DESTINATION share/gpipm_cmake/cmake)
