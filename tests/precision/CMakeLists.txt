# Precision, fill-rule and watertightness tests of the model (pure C++, fast):
# snapping, span interpolation error, UNORM rounding, the top-left rule,
# coverage exactness and watertightness, the pipelined reciprocal's bound and
# divider's exactness (recip_test.cpp), the texture sampler's filter, wraps and
# seams (tex_filter_test.cpp), the blending ALU (blend_test.cpp), the shading
# unit's pieces and formula (shade_test.cpp), each against an exact reference
# (double precision for the shading unit).
rs_add_gtest(precision_tests
  SOURCES
    snapping_test.cpp
    interp_test.cpp
    unorm_test.cpp
    coverage_test.cpp
    watertight_test.cpp
    recip_test.cpp
    tex_filter_test.cpp
    blend_test.cpp
    shade_test.cpp
  LIBS rs_model rs_host rs_reference)
target_include_directories(precision_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# 1/w and perspective-correct interpolation against exact references: rhw,
# the InterpPersp product and the perspective-correct quotient at pixel
# centres; the texture coordinate unit (tex_coord_test.cpp) on projected quads. The quotient needs the attribute set's InterpPersp rows, so this
# binary runs in every attribute set (label attrs).
rs_add_gtest(precision_persp_tests ATTRS
  SOURCES
    persp_test.cpp
    tex_coord_test.cpp
  LIBS rs_model rs_host rs_reference)
target_include_directories(precision_persp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
