# Thermo-creep DEM for thermal barrier coatings: top-level build.
# Libraries under libs/ do the work; apps/ are thin command-line tools; tests/ and bench/ mirror libs/.
cmake_minimum_required(VERSION 3.22)
project(tbc_dem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TBC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TBC_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TBC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(TBC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian 12 package; scripts/install-deps.sh installs exactly these.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(OpenMP)
find_package(VTK 9 REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)

add_compile_options(-Wall -Wextra)

add_subdirectory(libs)
add_subdirectory(apps)

if(TBC_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TBC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
