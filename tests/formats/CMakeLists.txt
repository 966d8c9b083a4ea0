# The formats generator: refuses what it does not understand; the C++ side packs
# exactly as the SystemVerilog side lays out.
rs_add_gtest(formats_tests ATTRS SOURCES formats_test.cpp LIBS rs_formats)
target_compile_definitions(formats_tests PRIVATE
  RS_FORMATS_GEN="$<TARGET_FILE:rs_formats_gen>"
  RS_FORMATS_DEF="${CMAKE_SOURCE_DIR}/rtl/rs_formats.def"
  RS_PKG_SV="${RS_PKG_SV}"
  RS_ATTRS="${RASTERSIM_ATTRS}")
add_dependencies(formats_tests rs_formats_gen)
