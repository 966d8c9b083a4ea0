# Whole frames, RTL against model, through the verilated core (rs_vcore):
# every scene beat for beat and pixel for pixel, with and without stalls;
# the checker's ability to fail; the watchdog; waveform windows; directed
# frames with fixed expectations (LESS on coplanar triangles, back-to-back
# fragments at one pixel through the depth unit's forwarding, the fast clear);
# the fast clear's cost and redraws with other clear values; blending and its
# read-modify-write interlock; a broken
# handshake inside the core ends the run (its stream assertions are live);
# the gated unit clocks run only for the draws that use their units; clock
# hooks added to the harness see every clock.
rs_add_gtest(frames_tests ATTRS
  SOURCES
    frames_test.cpp
    checker_test.cpp
    watchdog_test.cpp
    assert_test.cpp
    wave_test.cpp
    directed_test.cpp
    clear_test.cpp
    draws_test.cpp
    texture_test.cpp
    blend_test.cpp
    shade_test.cpp
    gate_test.cpp
    hook_test.cpp
  LIBS rs_vcore rs_host rs_reference)

# The rastersim program itself, run as a separate process.
rs_add_gtest(frames_cli_tests
  SOURCES cli_test.cpp
  LIBS rs_vcore rs_host rs_output)
target_compile_definitions(frames_cli_tests PRIVATE RASTERSIM_EXE="$<TARGET_FILE:rastersim>"
                           RS_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
add_dependencies(frames_cli_tests rastersim)

# The largest stream the program advertises (4096 x 4096, --engine both, bit
# exact) in memory bounded by the pipeline.
rs_add_gtest(frames_cli_memory_tests
  SOURCES cli_memory_test.cpp
  LIBS rs_vcore rs_host)
target_compile_definitions(frames_cli_memory_tests PRIVATE RASTERSIM_EXE="$<TARGET_FILE:rastersim>")
add_dependencies(frames_cli_memory_tests rastersim)

# Hostile inputs through the program: devices, FIFOs and folders as inputs,
# volume textures, Gray-Scott textures over their bound, a stop signal while
# textures are made.
rs_add_gtest(input_cli_tests
  SOURCES cli_input_test.cpp
  LIBS rs_host)
target_compile_definitions(input_cli_tests PRIVATE RASTERSIM_EXE="$<TARGET_FILE:rastersim>")
add_dependencies(input_cli_tests rastersim)

# What outputs may touch (devices, FIFOs, sockets, links, the run's inputs),
# a second stop signal, animate's folder and scene files, bench's options;
# the rastersim program run as a user runs it.
rs_add_gtest(frames_cli_outputs_tests
  SOURCES cli_outputs_test.cpp
  LIBS rs_vcore rs_host rs_output)
target_compile_definitions(frames_cli_outputs_tests PRIVATE RASTERSIM_EXE="$<TARGET_FILE:rastersim>"
                           RS_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                           RS_HOST_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/host/data")
add_dependencies(frames_cli_outputs_tests rastersim)

# Impossible values through the program: NaN, infinite, negative and
# overflowing numbers to render's, animate's and report's options, scene
# files whose camera, numbers or tessellation cannot be, OBJ meshes with NaN
# or overflowing indices, a misnamed triangle group; each refused where it is
# given, nothing left behind. --time moves the animated built-in scenes.
rs_add_gtest(values_cli_tests
  SOURCES cli_values_test.cpp
  LIBS rs_host)
target_compile_definitions(values_cli_tests PRIVATE RASTERSIM_EXE="$<TARGET_FILE:rastersim>"
                           RS_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
add_dependencies(values_cli_tests rastersim)
