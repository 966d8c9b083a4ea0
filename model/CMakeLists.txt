# Host stage: scenes, camera, tessellation, OBJ meshes, lighting, triangle files,
# textures.
file(GLOB RS_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
# The scene files of scenes/ embedded as raw string literals, so that `--scene
# NAME` works from any folder: written at configure time, which runs again when
# a file is added, removed or changed.
file(GLOB RS_SCENE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
set(RS_SCENE_ENTRIES "")
list(LENGTH RS_SCENE_FILES RS_SCENE_COUNT)
foreach(scene_file IN LISTS RS_SCENE_FILES)
  get_filename_component(scene_name ${scene_file} NAME_WLE)
  file(READ ${scene_file} scene_text)
  string(FIND "${scene_text}" ")rs_scene\"" scene_delim)
  if(NOT scene_delim EQUAL -1)
    message(FATAL_ERROR "${scene_file} holds )rs_scene\", the delimiter of its embedded text")
  endif()
  string(APPEND RS_SCENE_ENTRIES "    {\"${scene_name}\", R\"rs_scene(${scene_text})rs_scene\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${scene_file})
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/host/builtin_scene_files.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/gen/builtin_scene_files.cpp @ONLY)
# It feeds the hardware: host/to_hardware.hpp turns its stream into the
# model's and the RTL's input, so the host depends on the model (its formats,
# the texel memory's packing, the state helpers), never the other way round.
add_library(rs_host STATIC ${RS_HOST_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/gen/builtin_scene_files.cpp)
target_include_directories(rs_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_host PUBLIC glm::glm rs_formats rs_model Threads::Threads PRIVATE PkgConfig::OIIO
                      tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json)

# The references the pipeline's results are measured against, in double or
# exact arithmetic and independent of the model (they include none of its
# headers): the ideal renderer (reference/ideal.hpp), which ray-casts a scene's
# analytic surfaces, the exact raster reference (reference/exact_raster.hpp)
# and the ideal shading (reference/shade_ideal.hpp).
file(GLOB RS_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(rs_reference STATIC ${RS_REFERENCE_SOURCES})
target_include_directories(rs_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_reference PUBLIC rs_host rs_formats glm::glm)

# The bit-exact C++ mirror of rtl/: a file per unit, same names (rs_X.hpp and
# rs_X.cpp for rtl/rs_X.sv). It includes no host header and links nothing of
# the host's.
file(GLOB RS_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rs_*.cpp)
add_library(rs_model STATIC ${RS_MODEL_SOURCES})
target_include_directories(rs_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_model PUBLIC rs_formats)
