include(GoogleTest)

# rs_add_gtest(NAME SOURCES... LIBS libs...): one GoogleTest binary, tests discovered by CTest.
function(rs_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

add_subdirectory(host)
add_subdirectory(output)
add_subdirectory(rtl)
add_subdirectory(precision)
add_subdirectory(frames)
add_subdirectory(formats)
add_subdirectory(clip)
add_subdirectory(report)
