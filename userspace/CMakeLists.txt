cmake_minimum_required(VERSION 3.22)
# The project's one version, shared with the driver, DKMS and the Debian packages.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/../VERSION" ACCELCAL_VERSION LIMIT_COUNT 1)
project(iio-accel-cal VERSION ${ACCELCAL_VERSION} LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# The bench copies the binary from the top of the build tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBIIO REQUIRED IMPORTED_TARGET libiio)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
# Guests and cross builds need the program alone, on releases without Catch2 3.
option(ACCELCAL_UNIT_TESTS "Build the unit tests (needs Catch2 3)" ON)
if(ACCELCAL_UNIT_TESTS)
  find_package(Catch2 3 REQUIRED)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Werror)

# The arithmetic: no I/O, no device access.
add_library(accelcal_core STATIC
  lib/src/conversions.cpp
  lib/src/stats.cpp
  lib/src/stillness.cpp
  lib/src/solvers.cpp
  lib/src/offset_estimate.cpp
  lib/src/flip.cpp
  lib/src/limits.cpp
  lib/src/record.cpp
  lib/src/store_format.cpp)
target_include_directories(accelcal_core PUBLIC lib/include)
target_link_libraries(accelcal_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json
                                    PRIVATE Eigen3::Eigen)

# Devices and procedures; iio_backend.cpp is the only file that sees <iio.h>.
add_library(accelcal_app STATIC
  src/device/fake_device.cpp
  src/device/identity.cpp
  src/device/abandoned_buffer.cpp
  src/app/procedures.cpp
  src/app/safety.cpp
  src/app/recovery.cpp
  src/app/store.cpp
  src/app/lock.cpp
  src/app/sampling.cpp)
target_include_directories(accelcal_app PUBLIC src)
target_link_libraries(accelcal_app PUBLIC accelcal_core)

add_library(accelcal_iio STATIC src/device/iio_backend.cpp src/device/stderr_capture.cpp)
target_include_directories(accelcal_iio PUBLIC src)
target_link_libraries(accelcal_iio PUBLIC accelcal_app PRIVATE PkgConfig::LIBIIO)

add_executable(iio-accel-cal src/app/main.cpp src/app/cli.cpp)
target_compile_definitions(iio-accel-cal PRIVATE
  IIO_ACCEL_CAL_VERSION="${PROJECT_VERSION}")
target_link_libraries(iio-accel-cal PRIVATE accelcal_app accelcal_iio CLI11::CLI11)

# Bad command lines against the built program: needs neither Catch2 nor an accelerometer.
enable_testing()
add_test(NAME cli-input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_input.sh $<TARGET_FILE:iio-accel-cal>)

if(ACCELCAL_UNIT_TESTS)
  include(Catch)
  add_executable(unit-tests
    tests/test_conversions.cpp
    tests/test_solvers.cpp
    tests/test_offset_estimate.cpp
    tests/test_flip.cpp
    tests/test_stillness.cpp
    tests/test_limits_record.cpp
    tests/test_store.cpp
    tests/test_store_files.cpp
    tests/test_procedures.cpp
    tests/test_recovery.cpp)
  target_link_libraries(unit-tests PRIVATE accelcal_app Catch2::Catch2WithMain)
  set_target_properties(unit-tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  catch_discover_tests(unit-tests)
endif()

install(TARGETS iio-accel-cal RUNTIME DESTINATION bin)
install(FILES doc/iio-accel-cal.1 DESTINATION share/man/man1)
