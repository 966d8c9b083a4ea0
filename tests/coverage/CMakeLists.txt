# The coverage collection of the verilated models and its summary tool.
rs_add_gtest(coverage_tests SOURCES coverage_test.cpp LIBS rs_coverage)
target_include_directories(coverage_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(coverage_tests PRIVATE RS_COVERAGE_SUMMARY="$<TARGET_FILE:rs_coverage_summary>")
add_dependencies(coverage_tests rs_coverage_summary)
