// PolygonMesh (polygon_mesh.hpp): OBJ through tinyobjloader's ObjReader.
#include "host/polygon_mesh.hpp"

#include "host/input_file.hpp"

#include <tiny_obj_loader.h>

#include <regex>

namespace rs {
namespace {

// tinyobjloader's messages end in newlines and may hold several lines.
std::string tidy(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  const auto first = s.find_first_not_of(' '), last = s.find_last_not_of(' ');
  if (first == std::string::npos) return "";
  s = s.substr(first, last - first + 1);
  // Collapse the runs of blanks the newlines left.
  std::string out;
  for (char c : s)
    if (c != ' ' || out.empty() || out.back() != ' ') out += c;
  return out;
}

// "PATH:LINE: message" when tinyobjloader's message names a line
// ("... line 12.)"), else "PATH: message".
std::string located(const std::string& path, const std::string& message) {
  std::smatch m;
  static const std::regex line_re(R"(line (\d+))");
  if (std::regex_search(message, m, line_re)) return path + ":" + m[1].str() + ": " + message;
  return path + ": " + message;
}

}  // namespace

void PolygonMesh::Load(const std::string& path) {
  // tinyobjloader opens the file itself: first a check that it is a regular
  // file of a bounded size (host/input_file.hpp), which also bounds its lines.
  try {
    check_input_file(path, kMeshFileInput);
  } catch (const InputFileError& e) {
    throw MeshError(e.what());
  }
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    const std::string why = tidy(reader.Error());
    if (why.rfind("Cannot open file", 0) == 0) throw MeshError(path + ": cannot open the mesh file");
    throw MeshError(located(path, "cannot parse the mesh: " + (why.empty() ? std::string("unknown error") : why)));
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const long n_pos = long(attrib.vertices.size() / 3), n_nrm = long(attrib.normals.size() / 3),
             n_tex = long(attrib.texcoords.size() / 2);

  std::vector<VertexData> out;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const tinyobj::mesh_t& mesh = shape.mesh;
    std::size_t first = 0;
    for (std::size_t f = 0; f < mesh.num_face_vertices.size(); first += mesh.num_face_vertices[f], ++f) {
      const int corners = mesh.num_face_vertices[f];
      // Checked here: tinyobjloader only warns about an index past the end,
      // and lets a relative index reach before the start.
      auto where = [&] {
        return path + ": face " + std::to_string(f + 1) + (shape.name.empty() ? "" : " of '" + shape.name + "'");
      };
      std::vector<VertexData> poly;
      std::vector<bool> has_normal;
      for (int c = 0; c < corners; ++c) {
        const tinyobj::index_t& ix = mesh.indices[first + std::size_t(c)];
        if (ix.vertex_index < 0 || ix.vertex_index >= n_pos)
          throw MeshError(where() + ": vertex index " + std::to_string(ix.vertex_index + 1) + " outside the " +
                          std::to_string(n_pos) + " vertices");
        if (ix.normal_index >= n_nrm || ix.normal_index < -1)
          throw MeshError(where() + ": normal index " + std::to_string(ix.normal_index + 1) + " outside the " +
                          std::to_string(n_nrm) + " normals");
        if (ix.texcoord_index >= n_tex || ix.texcoord_index < -1)
          throw MeshError(where() + ": texture coordinate index " + std::to_string(ix.texcoord_index + 1) +
                          " outside the " + std::to_string(n_tex) + " coordinates");
        VertexData d;
        const std::size_t p = 3 * std::size_t(ix.vertex_index);
        d.position = glm::vec3(attrib.vertices[p], attrib.vertices[p + 1], attrib.vertices[p + 2]);
        bool nrm = false;
        if (ix.normal_index >= 0) {
          const std::size_t q = 3 * std::size_t(ix.normal_index);
          const glm::vec3 n(attrib.normals[q], attrib.normals[q + 1], attrib.normals[q + 2]);
          if (glm::length(n) > 0.0f) {
            d.normal = glm::normalize(n);
            nrm = true;
          }
        }
        if (ix.texcoord_index >= 0) {
          const std::size_t t = 2 * std::size_t(ix.texcoord_index);
          d.texcoord = glm::vec2(attrib.texcoords[t], attrib.texcoords[t + 1]);
        }
        poly.push_back(d);
        has_normal.push_back(nrm);
      }
      // Triangulated already; a fan in case a face came through with more corners.
      for (int c = 1; c + 1 < corners; ++c) {
        const int tri[3] = {0, c, c + 1};
        const glm::vec3 g = glm::cross(poly[std::size_t(c)].position - poly[0].position,
                                       poly[std::size_t(c + 1)].position - poly[0].position);
        const glm::vec3 face = glm::length(g) > 0.0f ? glm::normalize(g) : glm::vec3(0.0f, 0.0f, 1.0f);
        for (int k : tri) {
          VertexData d = poly[std::size_t(k)];
          if (!has_normal[std::size_t(k)]) d.normal = face;
          out.push_back(d);
        }
      }
    }
  }
  if (out.empty()) throw MeshError(path + ": no triangles (no face with three or more corners)");
  vtx_ = std::move(out);
  warnings_ = tidy(reader.Warning());
}

}  // namespace rs
