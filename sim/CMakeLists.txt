# Output writers: PNG / TIFF images, heat maps, stats.json, all-or-nothing output directories.
file(GLOB RS_OUTPUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/output/*.cpp)
add_library(rs_output STATIC ${RS_OUTPUT_SOURCES})
target_include_directories(rs_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/model)
target_link_libraries(rs_output PUBLIC PkgConfig::OIIO nlohmann_json::nlohmann_json)

# Coverage totals of a process, for the models of a coverage build (coverage/coverage.hpp).
add_library(rs_coverage STATIC ${CMAKE_CURRENT_SOURCE_DIR}/coverage/coverage.cpp)
target_include_directories(rs_coverage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The summary of a merged coverage file, with the reasons for what is not covered.
add_executable(rs_coverage_summary ${CMAKE_CURRENT_SOURCE_DIR}/coverage/coverage_summary.cpp)
target_link_libraries(rs_coverage_summary PRIVATE rs_coverage rs_output rs_host)

# The verilated raster core and its harness. FST tracing is compiled in once
# and switched on at run time for the requested window.
# The draw's clock hooks (the stimulus, stalls, fault injection, the waveform
# window, the watchdog) are in harness/.
file(GLOB RS_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)
add_library(rs_vcore STATIC ${CMAKE_CURRENT_SOURCE_DIR}/core_sim.cpp ${CMAKE_CURRENT_SOURCE_DIR}/wave_view.cpp
  ${RS_HARNESS_SOURCES})
target_include_directories(rs_vcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_vcore PUBLIC rs_model rs_host rs_coverage)
# -Werror-USERFATAL: a parameter out of its limits (an elaboration-time $fatal in
# rtl/) stops the build, which -Wno-fatal alone would let through as a warning.
verilate(rs_vcore ${RS_VERILATE_COVERAGE}
  SOURCES ${RS_LINT_WAIVERS} ${RS_RTL_SOURCES}
  TOP_MODULE rs_core
  PREFIX Vrs_core
  TRACE_FST
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal -Werror-USERFATAL --assert --timescale 1ns/1ns
    --trace-structs)

# The fuzzer: random streams, their run through both engines, the shrinker.
file(GLOB RS_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp)
add_library(rs_fuzz STATIC ${RS_FUZZ_SOURCES})
target_link_libraries(rs_fuzz PUBLIC rs_vcore rs_output rs_host CLI11::CLI11 nlohmann_json::nlohmann_json)

# The command-line program.
# The reports: sweeps of the pipeline's knobs, measured against the ideal
# renderer, with plots drawn by PLplot (cairo PNG driver).
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
file(GLOB RS_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
add_library(rs_report STATIC ${RS_REPORT_SOURCES})
target_include_directories(rs_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_report PUBLIC rs_vcore rs_output rs_host rs_reference CLI11::CLI11 PkgConfig::PLPLOT)

add_executable(rastersim ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/render.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/animate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench_fuzz.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench_memory.cpp)
target_link_libraries(rastersim PRIVATE rs_fuzz)
target_link_libraries(rastersim PRIVATE rs_report rs_vcore rs_output rs_host CLI11::CLI11 Threads::Threads)
