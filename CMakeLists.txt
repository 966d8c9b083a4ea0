# rastersim: a cycle-accurate simulator of a fixed-function rasterizer.
# Top-level build: finds the packages, generates the shared formats, and adds
# the RTL model, the C++ reference model, the harness and the tests.
cmake_minimum_required(VERSION 3.22)
project(rastersim LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT})
find_package(glm REQUIRED)
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# OBJ files for PolygonMesh (model/host/polygon_mesh.hpp): Debian's
# libtinyobjloader-dev installs a CMake config with tinyobjloader::tinyobjloader.
find_package(tinyobjloader REQUIRED)
# Debian 12's OpenImageIO CMake config names an OpenCV include directory that
# is not installed; pkg-config describes the library without it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_compile_options(-Wall -Wextra)

enable_testing()

# One source of truth for every number format and packed layout shared by the
# RTL and the model: rtl/rs_formats.def -> rs_pkg.sv and rs_formats.hpp.
add_subdirectory(rtl)
add_subdirectory(model)
add_subdirectory(sim)
option(RASTERSIM_TESTS "build the test suite" ON)
if(RASTERSIM_TESTS)
  add_subdirectory(tests)
endif()
