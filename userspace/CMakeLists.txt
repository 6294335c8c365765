cmake_minimum_required(VERSION 3.22)
project(iio-accel-cal VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# The bench copies the binary from the top of the build tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(Catch2 3 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)

# The arithmetic: no I/O, no device access.
add_library(accelcal_core STATIC
  lib/src/conversions.cpp
  lib/src/stats.cpp
  lib/src/stillness.cpp
  lib/src/solvers.cpp
  lib/src/limits.cpp
  lib/src/record.cpp
  lib/src/store_format.cpp)
target_include_directories(accelcal_core PUBLIC lib/include)
target_link_libraries(accelcal_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json
                                    PRIVATE Eigen3::Eigen)

enable_testing()
include(Catch)
add_executable(unit-tests
  tests/test_conversions.cpp
  tests/test_solvers.cpp
  tests/test_stillness.cpp
  tests/test_limits_record.cpp
  tests/test_store.cpp)
target_link_libraries(unit-tests PRIVATE accelcal_core Catch2::Catch2WithMain)
set_target_properties(unit-tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
catch_discover_tests(unit-tests)

