# Tests of the host stage: camera and transforms, tessellation, lighting,
# scenes and triangle files; the ideal renderer; textures (pyramids, files, packing); the clipper and z-fighting scenes reach the model;
# the snakes' surfaces, OBJ meshes (test files in data/) and reaction-diffusion textures; scene files (scenes/);
# what the host leaves out (textures no draw uses) and the tessellation chosen from the projected size;
# hostile inputs (devices, FIFOs, sizes and lines over their bounds, volume textures, Gray-Scott work, stop requests).
rs_add_gtest(host_tests
  SOURCES
    camera_test.cpp
    param_surface_test.cpp
    snake_surfaces_test.cpp
    polygon_mesh_test.cpp
    reaction_diffusion_test.cpp
    shading_test.cpp
    scenes_test.cpp
    clip_scenes_test.cpp
    triangle_file_test.cpp
    input_fixed_test.cpp
    ideal_test.cpp
    texture_test.cpp
    scene_file_test.cpp
    leave_out_test.cpp
    hostile_input_test.cpp
  LIBS rs_host rs_model rs_reference PkgConfig::OIIO)
target_compile_definitions(host_tests PRIVATE RS_HOST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_definitions(host_tests PRIVATE RS_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_compile_definitions(host_tests PRIVATE RS_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
