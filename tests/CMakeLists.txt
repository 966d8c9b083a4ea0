include(GoogleTest)

# rs_add_gtest(NAME [ATTRS] SOURCES... LIBS libs...): one GoogleTest binary, tests
# discovered by CTest. ATTRS: its tests depend on the attribute set (they drive
# the RTL or check the generated table); they carry the label "attrs", and the
# target attrs_tests builds every such binary (run.sh builds and runs them in a
# second folder configured with RASTERSIM_ATTRS=wide: ctest -L attrs).
function(rs_add_gtest name)
  cmake_parse_arguments(ARG "ATTRS" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  if(ARG_ATTRS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS attrs)
    set_property(GLOBAL APPEND PROPERTY RS_ATTRS_TARGETS ${name})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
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

get_property(rs_attrs_targets GLOBAL PROPERTY RS_ATTRS_TARGETS)
add_custom_target(attrs_tests)
add_dependencies(attrs_tests ${rs_attrs_targets})
