cmake_minimum_required(VERSION 3.22)
project(shoal VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(SHOAL_WERROR "Treat warnings as errors" OFF)
option(SHOAL_BUILD_TESTS "Build the tests" ON)
option(SHOAL_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ShoalWarnings)
include(ShoalIdl)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CGAL REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)

# Where processes find the Fast DDS XML profiles when no --profile is given.
set(SHOAL_PROFILES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/deploy/profiles")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(comm)
add_subdirectory(simulator)
add_subdirectory(agents)
add_subdirectory(coordinator)
add_subdirectory(monitor)
add_subdirectory(launcher)

if(SHOAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHOAL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
