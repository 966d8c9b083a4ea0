# Host stage: scenes, camera, tessellation, OBJ meshes, lighting, triangle files,
# textures.
file(GLOB RS_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
add_library(rs_host STATIC ${RS_HOST_SOURCES})
target_include_directories(rs_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_host PUBLIC glm::glm rs_formats Threads::Threads PRIVATE PkgConfig::OIIO
                      tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json)

# The bit-exact C++ mirror of rtl/: one stage per unit, same names.
file(GLOB RS_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rs_*.cpp)
add_library(rs_model STATIC ${RS_MODEL_SOURCES})
target_include_directories(rs_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_model PUBLIC rs_formats rs_host)
