// PolygonMesh: the OBJ test meshes of tests/host/data (triangulation,
// normals and texture coordinates from the file or from the faces, winding,
// closedness) and the refusals of bad files.
#include "host/polygon_mesh.hpp"
#include "mesh_checks.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace rs {
namespace {

namespace fs = std::filesystem;

const std::string kData = RS_HOST_TEST_DATA;

// The outward axis of the cube face a triangle lies in (its centroid's
// largest coordinate).
glm::vec3 cube_face_axis(const VertexData* t) {
  const glm::vec3 c = (t[0].position + t[1].position + t[2].position) / 3.0f;
  const glm::vec3 a = glm::abs(c);
  if (a.x >= a.y && a.x >= a.z) return glm::vec3(c.x > 0 ? 1 : -1, 0, 0);
  if (a.y >= a.z) return glm::vec3(0, c.y > 0 ? 1 : -1, 0);
  return glm::vec3(0, 0, c.z > 0 ? 1 : -1);
}

TEST(PolygonMesh, CubeQuadsTriangulatedWithTheFilesNormals) {
  const PolygonMesh m(kData + "/cube.obj");
  ASSERT_EQ(m.triangle_count(), 12u);  // six quads, two triangles each
  test::expect_closed(m);
  test::expect_ccw_about_normals(m);
  EXPECT_NEAR(test::signed_volume(m), 8.0, 1e-5);  // CCW from outside
  const auto& vtx = m.vertices();
  int slanted = 0, faces = 0;
  for (std::size_t k = 0; k < vtx.size(); k += 3) {
    const glm::vec3 axis = cube_face_axis(&vtx[k]);
    for (int c = 0; c < 3; ++c) {
      const VertexData& v = vtx[k + std::size_t(c)];
      EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
      EXPECT_TRUE(v.texcoord.x == 0.0f || v.texcoord.x == 1.0f);
      EXPECT_TRUE(v.texcoord.y == 0.0f || v.texcoord.y == 1.0f);
      if (axis.x == 1.0f) {
        // The file's slanted normal, normalised, not the face's.
        EXPECT_NEAR(glm::distance(v.normal, glm::normalize(glm::vec3(2, 1, 0))), 0.0f, 1e-6f);
        ++slanted;
      } else {
        // The file's normal, or (on -y, which names none) the face normal.
        EXPECT_NEAR(glm::distance(v.normal, axis), 0.0f, 1e-6f) << "triangle " << k / 3;
        if (axis.y == -1.0f) ++faces;
      }
    }
  }
  EXPECT_EQ(slanted, 6);
  EXPECT_EQ(faces, 6);
  // The quad's corners keep their texture coordinates: the +z face's corner
  // (1, 1, 1) is its third, vt (1, 1).
  bool found = false;
  for (const VertexData& v : vtx)
    if (v.position == glm::vec3(1, 1, 1) && v.normal == glm::vec3(0, 0, 1)) {
      EXPECT_EQ(v.texcoord, glm::vec2(1, 1));
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST(PolygonMesh, TetrahedronFaceNormalsAndRelativeIndices) {
  PolygonMesh m;
  m.Load(kData + "/tetra.obj");
  ASSERT_EQ(m.triangle_count(), 4u);
  test::expect_closed(m);
  test::expect_ccw_about_normals(m);
  EXPECT_NEAR(test::signed_volume(m), 1.0 / 6.0, 1e-6);
  const auto& vtx = m.vertices();
  // Face normals: perpendicular to the triangle's edges, pointing away from
  // the opposite vertex (the centroid of the solid is (1/4, 1/4, 1/4)).
  for (std::size_t k = 0; k < vtx.size(); k += 3) {
    for (int c = 0; c < 3; ++c) {
      const glm::vec3 n = vtx[k + std::size_t(c)].normal;
      EXPECT_NEAR(glm::dot(n, vtx[k + 1].position - vtx[k].position), 0.0f, 1e-6f);
      EXPECT_NEAR(glm::dot(n, vtx[k + 2].position - vtx[k].position), 0.0f, 1e-6f);
      EXPECT_GT(glm::dot(n, vtx[k].position - glm::vec3(0.25f)), 0.0f);
      EXPECT_EQ(vtx[k + std::size_t(c)].texcoord, glm::vec2(0.0f));
    }
  }
  // The first face, "f -4 -2 -3", is the file's vertices 1 3 2.
  EXPECT_EQ(vtx[0].position, glm::vec3(0, 0, 0));
  EXPECT_EQ(vtx[1].position, glm::vec3(0, 1, 0));
  EXPECT_EQ(vtx[2].position, glm::vec3(1, 0, 0));
  EXPECT_NE(m.warnings().find("tetra_missing.mtl"), std::string::npos) << m.warnings();
}

class PolygonMeshErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rs_mesh_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  // Load's message, or "" if it loaded.
  static std::string error_of(const std::string& path) {
    try {
      PolygonMesh m(path);
    } catch (const MeshError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(PolygonMeshErrors, MissingFile) {
  const std::string p = (dir_ / "nowhere.obj").string();
  const std::string e = error_of(p);
  EXPECT_EQ(e.rfind(p + ": ", 0), 0u) << e;
  EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
}

TEST_F(PolygonMeshErrors, ParseErrorNamesTheLine) {
  // Index 0 is not an OBJ index: tinyobjloader refuses the face on line 5.
  const std::string p = write("zero.obj", "# a comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  const std::string e = error_of(p);
  EXPECT_EQ(e.rfind(p + ":5: ", 0), 0u) << e;
}

TEST_F(PolygonMeshErrors, IndexOutsideTheFile) {
  const std::string p = write("far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
  const std::string e = error_of(p);
  EXPECT_EQ(e.rfind(p + ": face 2", 0), 0u) << e;
  EXPECT_NE(e.find("vertex index 9"), std::string::npos) << e;
  const std::string q = write("before.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  EXPECT_EQ(error_of(q).rfind(q + ": face 1", 0), 0u) << error_of(q);
  const std::string n = write("normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
  EXPECT_NE(error_of(n).find("normal index 2"), std::string::npos) << error_of(n);
}

TEST_F(PolygonMeshErrors, NoTriangles) {
  for (const std::string& text : {std::string("# nothing\n"), std::string("v 0 0 0\nv 1 0 0\nl 1 2\n"), std::string()}) {
    const std::string p = write("empty.obj", text);
    const std::string e = error_of(p);
    EXPECT_EQ(e.rfind(p + ": no triangles", 0), 0u) << e;
  }
}

TEST_F(PolygonMeshErrors, FailedLoadKeepsTheMesh) {
  PolygonMesh m(kData + "/tetra.obj");
  EXPECT_THROW(m.Load((dir_ / "nowhere.obj").string()), MeshError);
  EXPECT_EQ(m.triangle_count(), 4u);
}

}  // namespace
}  // namespace rs
