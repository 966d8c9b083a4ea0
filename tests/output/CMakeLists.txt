# Tests of the output writers.
rs_add_gtest(rs_output_tests
  SOURCES
    output_dir_test.cpp
    output_safety_test.cpp
    images_test.cpp
    stats_test.cpp
    progress_test.cpp
  LIBS rs_output)
