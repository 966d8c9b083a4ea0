# Precision, fill-rule and watertightness tests of the model (pure C++, fast):
# snapping, span interpolation error, UNORM rounding, the top-left rule,
# coverage exactness and watertightness, the pipelined reciprocal's bound and
# divider's exactness (test_recip.cpp), the texture sampler's filter, wraps and
# seams (test_tex_filter.cpp), the blending ALU (test_blend.cpp), the shading
# unit's pieces and formula (test_shade.cpp), each against an exact reference
# (double precision for the shading unit).
rs_add_gtest(precision_tests
  SOURCES
    test_snapping.cpp
    test_interp.cpp
    test_unorm.cpp
    test_coverage.cpp
    test_watertight.cpp
    test_recip.cpp
    test_tex_filter.cpp
    test_blend.cpp
    test_shade.cpp
  LIBS rs_model rs_host)
target_include_directories(precision_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# 1/w and perspective-correct interpolation against exact references: rhw,
# the InterpPersp product and the perspective-correct quotient at pixel
# centres; the texture coordinate unit (test_tex_coord.cpp) on projected quads. The quotient needs the attribute set's InterpPersp rows, so this
# binary runs in every attribute set (label attrs).
rs_add_gtest(precision_persp_tests ATTRS
  SOURCES
    test_persp.cpp
    test_tex_coord.cpp
  LIBS rs_model rs_host)
target_include_directories(precision_persp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
