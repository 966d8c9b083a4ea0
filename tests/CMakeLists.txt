include(GoogleTest)

# The binaries that run again in the sanitizer build (RASTERSIM_SANITIZE,
# CMakeLists.txt): the host code, the model, the output writers, the formats and
# the CLI, each through its tests. Their tests carry the label "sanitize", and
# the target sanitize_tests builds them (run.sh builds and runs them in
# $BUILD-asan: ctest -L sanitize). The RTL's own benches and whole frames are
# left out: their time is the verilated core's, which stays unsanitized.
set(RS_SANITIZE_TESTS host_tests rs_output_tests formats_tests formats_union_tests formats_taps_tests
    frames_cli_tests input_cli_tests frames_cli_outputs_tests values_cli_tests report_tests clip_tests)

# rs_add_gtest(NAME [ATTRS] SOURCES... LIBS libs...): one GoogleTest binary, tests
# discovered by CTest. ATTRS: its tests depend on the attribute set (they drive
# the RTL or check the generated table); they carry the label "attrs", and the
# target attrs_tests builds every such binary (run.sh builds and runs them in a
# second folder configured with RASTERSIM_ATTRS=wide: ctest -L attrs). A binary
# named in RS_SANITIZE_TESTS carries the label "sanitize" as well.
function(rs_add_gtest name)
  cmake_parse_arguments(ARG "ATTRS" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  set(labels "")
  if(ARG_ATTRS)
    list(APPEND labels attrs)
    set_property(GLOBAL APPEND PROPERTY RS_ATTRS_TARGETS ${name})
  endif()
  if(name IN_LIST RS_SANITIZE_TESTS)
    list(APPEND labels sanitize)
    set_property(GLOBAL APPEND PROPERTY RS_SANITIZE_TARGETS ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  # The labels, set by a script CTest reads after the discovered tests' own
  # (gtest_discover_tests' PROPERTIES cannot carry a list such as two labels).
  if(labels)
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${script} "foreach(t IN LISTS ${name}_TESTS)\n"
                         "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${labels}\")\n"
                         "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
  endif()
endfunction()

add_subdirectory(host)
add_subdirectory(output)
add_subdirectory(rtl)
add_subdirectory(precision)
add_subdirectory(frames)
add_subdirectory(formats)
add_subdirectory(clip)
add_subdirectory(report)
add_subdirectory(stream_fuzz)
add_subdirectory(coverage)

# The fuzz targets, here as replay programs: their regression inputs run as
# tests of every build (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

get_property(rs_attrs_targets GLOBAL PROPERTY RS_ATTRS_TARGETS)
add_custom_target(attrs_tests)
add_dependencies(attrs_tests ${rs_attrs_targets})
get_property(rs_sanitize_targets GLOBAL PROPERTY RS_SANITIZE_TARGETS)
add_custom_target(sanitize_tests)
add_dependencies(sanitize_tests ${rs_sanitize_targets})
