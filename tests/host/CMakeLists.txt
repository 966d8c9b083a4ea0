# Tests of the host stage: camera and transforms, tessellation, lighting,
# scenes and triangle files; the ideal renderer; textures (pyramids, files, packing); the clipper and z-fighting scenes reach the model;
# the snakes' surfaces, OBJ meshes (test files in data/) and reaction-diffusion textures; scene files (scenes/);
# what the host leaves out (textures no draw uses) and the tessellation chosen from the projected size;
# hostile inputs (devices, FIFOs, sizes and lines over their bounds, volume textures, Gray-Scott work, stop requests).
rs_add_gtest(host_tests
  SOURCES
    test_camera.cpp
    test_param_surface.cpp
    test_snake_surfaces.cpp
    test_polygon_mesh.cpp
    test_reaction_diffusion.cpp
    test_shading.cpp
    test_scenes.cpp
    test_clip_scenes.cpp
    test_triangle_file.cpp
    test_input_fixed.cpp
    test_ideal.cpp
    test_texture.cpp
    test_scene_file.cpp
    test_leave_out.cpp
    test_hostile_input.cpp
  LIBS rs_host rs_model PkgConfig::OIIO)
target_compile_definitions(host_tests PRIVATE RS_HOST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_definitions(host_tests PRIVATE RS_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_compile_definitions(host_tests PRIVATE RS_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
