# The reports: measures, plots, and `rastersim report` run as a separate process.
rs_add_gtest(report_tests SOURCES report_test.cpp LIBS rs_report)
target_compile_definitions(report_tests PRIVATE RASTERSIM_EXE="$<TARGET_FILE:rastersim>")
add_dependencies(report_tests rastersim)
