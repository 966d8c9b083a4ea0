# The stream fuzzer (sim/fuzz/, `rastersim fuzz`): its generator, shards and
# shrinker, and a few streams through both engines; the CLI and the CI's
# campaign (a fixed seed, 10^6 triangles and 10^7 fragments) as a process.
rs_add_gtest(stream_fuzz_tests ATTRS
  SOURCES stream_fuzz_test.cpp
  LIBS rs_fuzz)

rs_add_gtest(stream_fuzz_cli_tests
  SOURCES stream_fuzz_cli_test.cpp
  LIBS rs_host nlohmann_json::nlohmann_json)
target_compile_definitions(stream_fuzz_cli_tests PRIVATE RASTERSIM_EXE="$<TARGET_FILE:rastersim>")
add_dependencies(stream_fuzz_cli_tests rastersim)
