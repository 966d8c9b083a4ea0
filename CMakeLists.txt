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
# Verilator's runtime headers are a system library's: their warnings (unused
# parameters in verilated_types.h) are not the project's. GCC takes a folder
# given by both -I (as verilate() adds it) and -isystem as a system folder.
include_directories(SYSTEM ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
# RASTERSIM_WERROR: every warning an error (./run.sh builds so, and CI with
# it): the build stays free of warnings.
option(RASTERSIM_WERROR "treat compiler warnings as errors" OFF)
if(RASTERSIM_WERROR)
  add_compile_options(-Werror)
endif()

# RASTERSIM_SANITIZE: AddressSanitizer and UndefinedBehaviorSanitizer (with
# float-cast-overflow, which -fsanitize=undefined leaves out in GCC) on every
# target's own sources; any report ends the program with exit code 70
# (sim/sanitizer_defaults.cpp), so that it fails its test. The sources Verilator
# generates, and its runtime, are left as in a normal build: the RTL's C++ is
# generated, not written, sanitizing rs_core's would multiply its compile time, and
# left unsanitized its objects are the normal build's (one ccache entry for
# both). Use its own build folder (./run.sh test: build-asan, ctest -L sanitize).
# RASTERSIM_FUZZ: a build folder of the libFuzzer targets alone (tests/fuzz;
# clang only): the same sanitizers, every library instrumented for coverage.
option(RASTERSIM_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RASTERSIM_FUZZ "build only the libFuzzer targets of tests/fuzz (clang; implies the sanitizers)" OFF)
set(RS_SANITIZE_FLAGS "")
if(RASTERSIM_SANITIZE OR RASTERSIM_FUZZ)
  set(RS_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
      -fno-omit-frame-pointer -g1)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND RS_SANITIZE_FLAGS -Wno-maybe-uninitialized)  # false alarms in sanitized code (std::regex)
  endif()
endif()
if(RASTERSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RASTERSIM_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
  endif()
  list(APPEND RS_SANITIZE_FLAGS -fsanitize=fuzzer-no-link)
endif()

# RASTERSIM_COVERAGE: the verilated core and the unit benches' model built with Verilator's
# --coverage (line, branch, toggle and the RTL's named cover points); every model's counts
# are written where RASTERSIM_COVERAGE_DIR names (sim/coverage/coverage.hpp). Use its own
# build folder (./run.sh coverage: build-cov).
option(RASTERSIM_COVERAGE "build the verilated models with Verilator's coverage" OFF)
set(RS_VERILATE_COVERAGE "")
if(RASTERSIM_COVERAGE)
  set(RS_VERILATE_COVERAGE COVERAGE)
endif()

enable_testing()

# One source of truth for every number format and packed layout shared by the
# RTL and the model: rtl/rs_formats.def -> rs_pkg.sv and rs_formats.hpp.
add_subdirectory(rtl)
add_subdirectory(model)
option(RASTERSIM_TESTS "build the test suite" ON)
if(RASTERSIM_FUZZ)
  # The fuzz targets need the host and the model only: no verilated core.
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(sim)
  if(RASTERSIM_TESTS)
    add_subdirectory(tests)
  endif()
endif()

# rs_compiled_targets(DIR OUT): every executable and library target defined in
# DIR and the folders below it, now that all are defined.
function(rs_compiled_targets dir out)
  set(found "")
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY)$")
      list(APPEND found ${t})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d IN LISTS subdirs)
    rs_compiled_targets(${d} below)
    list(APPEND found ${below})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()
rs_compiled_targets(${PROJECT_SOURCE_DIR} rs_all_targets)

# The sanitizer flags onto every compiled target of the build. A target with
# verilated sources (found by where Verilator writes them: its runtime under
# VERILATOR_ROOT, its output under the target's CMakeFiles folder) gets them on
# its other sources only.
if(RS_SANITIZE_FLAGS)
  foreach(t IN LISTS rs_all_targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_link_options(${t} PRIVATE ${RS_SANITIZE_FLAGS})
      get_target_property(fuzz ${t} RS_FUZZ_TARGET)
      if(NOT fuzz)  # libFuzzer has its own ways to end a run
        target_sources(${t} PRIVATE ${PROJECT_SOURCE_DIR}/sim/sanitizer_defaults.cpp)
      endif()
    endif()
    get_target_property(sources ${t} SOURCES)
    get_target_property(src_dir ${t} SOURCE_DIR)
    get_target_property(bin_dir ${t} BINARY_DIR)
    set(own "")
    set(verilated FALSE)
    foreach(s IN LISTS sources)
      if(NOT s MATCHES "\\.(cpp|cc|cxx)$")
        continue()
      endif()
      get_filename_component(s "${s}" ABSOLUTE BASE_DIR ${src_dir})
      string(FIND "${s}" "${VERILATOR_ROOT}/" in_root)
      string(FIND "${s}" "${bin_dir}/CMakeFiles/${t}.dir/" in_vdir)
      if(in_root EQUAL 0 OR in_vdir EQUAL 0)
        set(verilated TRUE)
      else()
        list(APPEND own "${s}")
      endif()
    endforeach()
    if(verilated)
      set_property(SOURCE ${own} TARGET_DIRECTORY ${t} APPEND PROPERTY COMPILE_OPTIONS ${RS_SANITIZE_FLAGS})
    else()
      target_compile_options(${t} PRIVATE ${RS_SANITIZE_FLAGS})
    endif()
  endforeach()
endif()

# Verilator's runtime sources (verilated.cpp and the rest, compiled into each
# verilated target) include their headers by quotes from their own folder,
# where -isystem does not reach: the one warning they give with -Wextra
# (an unused parameter in verilated_types.h) is silenced on them alone.
foreach(t IN LISTS rs_all_targets)
  get_target_property(sources ${t} SOURCES)
  foreach(s IN LISTS sources)
    string(FIND "${s}" "${VERILATOR_ROOT}/include/" in_root)
    if(in_root EQUAL 0)
      set_property(SOURCE ${s} TARGET_DIRECTORY ${t} APPEND PROPERTY COMPILE_OPTIONS -Wno-unused-parameter)
    endif()
  endforeach()
endforeach()
