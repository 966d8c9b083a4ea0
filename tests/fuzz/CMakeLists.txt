# Fuzz targets of the host's loaders, one per parser (fuzz_<name>.cpp, each a
# libFuzzer entry point LLVMFuzzerTestOneInput):
#   triangle_file  read_triangle_file, and the writer's read-back
#   scene_file     load_scene_file, instantiate and Render
#   obj            PolygonMesh's OBJ loader
#   texture        load_texture (an extension byte, then the image file)
# corpus/<name>/ holds the seeds (small valid and edge inputs), <name>.dict
# the words of the format (libFuzzer's -dict), regressions/<name>/ every
# input a campaign found to crash, hang or leak.
#
# In a RASTERSIM_FUZZ build (clang) each links libFuzzer (-fsanitize=fuzzer):
# run.sh fuzz runs the campaigns. In any other build each links replay_main.cpp
# instead, and the tests fuzz.<name>.corpus and fuzz.<name>.regressions run
# every seed and every regression input once (in the sanitizer build, under
# ASan and UBSan; label "sanitize").
set(RS_FUZZ_NAMES triangle_file scene_file obj texture)
add_custom_target(fuzz_targets)

foreach(name IN LISTS RS_FUZZ_NAMES)
  set(target fuzz_${name})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(${target} PRIVATE rs_host)
  if(RASTERSIM_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set_property(TARGET ${target} PROPERTY RS_FUZZ_TARGET TRUE)
  else()
    target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
  endif()
  add_dependencies(fuzz_targets ${target})
  set_property(GLOBAL APPEND PROPERTY RS_SANITIZE_TARGETS ${target})

  # Seeds and regressions replayed once each (a libFuzzer binary given files
  # runs them and stops; replay_main does the same).
  foreach(kind corpus regressions)
    file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${name}/*)
    if(inputs)
      add_test(NAME fuzz.${name}.${kind} COMMAND ${target} ${inputs})
      set_tests_properties(fuzz.${name}.${kind} PROPERTIES TIMEOUT 300 LABELS "sanitize;fuzz")
    endif()
  endforeach()
endforeach()
target_link_libraries(fuzz_texture PRIVATE PkgConfig::OIIO)

# The image seeds' writer (see make_texture_seeds.cpp), built on demand.
add_executable(make_texture_seeds EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/make_texture_seeds.cpp)
target_link_libraries(make_texture_seeds PRIVATE PkgConfig::OIIO)
