# Model-level tests of the clipper (model/rs_clipper.cpp, mirrored by
# rtl/rs_clipper.sv): outcodes, Sutherland-Hodgman, crossing accuracy,
# crack freedom and a watertight clipped mesh.
rs_add_gtest(clip_tests
  SOURCES
    stiff_test.cpp
    trivial_test.cpp
    watertight_test.cpp
    accuracy_test.cpp
  LIBS rs_model rs_host)
