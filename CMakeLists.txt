cmake_minimum_required(VERSION 3.25)
project(stereomocap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SMC_BUILD_TESTS "Build the tests and benchmarks" ON)
option(SMC_WERROR "Treat compiler warnings as errors" OFF)
option(SMC_SANITIZE "Sanitizers to build with: address,undefined | thread | empty" "")
set(SMC_SANITIZE "" CACHE STRING "Sanitizers: address,undefined | thread | empty")

# ccache, where installed, shares object files between build folders and rebuilds.
find_program(SMC_CCACHE ccache)
if(SMC_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SMC_CCACHE}")
endif()

include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d video objdetect)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(server)

if(SMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
