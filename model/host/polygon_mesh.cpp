// PolygonMesh (polygon_mesh.hpp): OBJ through tinyobjloader's ObjReader.
#include "host/polygon_mesh.hpp"

#include "host/input_file.hpp"

#include <tiny_obj_loader.h>

#include <charconv>
#include <climits>
#include <cmath>
#include <regex>
#include <string_view>
#include <vector>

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

// The file's numbers, line by line, before its data is used: tinyobjloader
// reads "nan" and "inf" as numbers and an index past int's range as whatever
// its overflow gives (possibly a valid index), and names no line for either.
// Vertex values (v, vn, vt) must be finite and within +-kMeshCoordMax, face
// indices (f) within int's range; the rest is tinyobjloader's, and the
// indices' meaning is checked on its data below.
// Returns the material libraries the file names (mtllib), which are never
// read: rastersim takes no materials from a mesh.
std::vector<std::string> check_numbers(const std::string& path, const std::string& text) {
  std::vector<std::string> libraries;
  // Lines end at '\n' or at '\r', as tinyobjloader reads them; the number
  // given is the '\n' line's.
  long line_no = 1;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find_first_of("\r\n", at);
    if (end == std::string::npos) end = text.size();
    std::string_view t = std::string_view(text).substr(at, end - at);
    if (at > 0 && text[at - 1] == '\n') ++line_no;
    at = end + 1;
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
    auto next_word = [&]() {
      std::size_t i = 0;
      while (i < t.size() && blank(t[i])) ++i;
      std::size_t j = i;
      while (j < t.size() && !blank(t[j])) ++j;
      const std::string_view w = t.substr(i, j - i);
      t.remove_prefix(j);
      return w;
    };
    const std::string_view key = next_word();
    if (key == "mtllib") {
      for (std::string_view w = next_word(); !w.empty() && w[0] != '#'; w = next_word()) libraries.emplace_back(w);
      continue;
    }
    const bool vertex = key == "v" || key == "vn" || key == "vt", face = key == "f";
    if (!vertex && !face) continue;
    auto fail = [&](const std::string& what) {
      throw MeshError(path + ":" + std::to_string(line_no) + ": " + what);
    };
    for (std::string_view w = next_word(); !w.empty() && w[0] != '#'; w = next_word()) {
      if (vertex) {
        double v = 0.0;
        std::string_view d = w.size() > 1 && w[0] == '+' ? w.substr(1) : w;
        const auto [ptr, ec] = std::from_chars(d.data(), d.data() + d.size(), v);
        if (ptr != d.data() + d.size()) continue;  // not a number at all: tinyobjloader's to refuse
        if (ec == std::errc::result_out_of_range && std::fabs(std::strtod(std::string(d).c_str(), nullptr)) < 1.0)
          continue;  // too small for a double: it reads as 0
        if (ec != std::errc() || !std::isfinite(v) || std::fabs(v) > kMeshCoordMax)
          fail(std::string("'").append(key).append("' value '").append(w).append("' is not a finite number within +-") +
               std::to_string(long(kMeshCoordMax)));
      } else {
        // v, v/vt, v//vn, v/vt/vn: each given part an integer within int's range.
        for (std::size_t a = 0; a <= w.size();) {
          const std::size_t b = std::min(w.find('/', a), w.size());
          const std::string_view part = w.substr(a, b - a);
          long long k = 0;
          const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), k);
          if (!part.empty() && (ec == std::errc::result_out_of_range ||
                                (ec == std::errc() && ptr == part.data() + part.size() && (k > INT_MAX || k < -INT_MAX))))
            fail("face index '" + std::string(part) + "' is out of range (an OBJ index lies within +-" +
                 std::to_string(INT_MAX) + ")");
          a = b + 1;
        }
      }
    }
  }
  return libraries;
}

}  // namespace

void PolygonMesh::Load(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  // Read through the bounded reader (a regular file of a bounded size,
  // host/input_file.hpp), then parsed from memory with no material
  // text: tinyobjloader would open whatever an mtllib line names (a device, a
  // FIFO, a file of any size), and materials are not used.
  std::string text;
  try {
    text = InputFile(path, kMeshFileInput).read_all();
  } catch (const InputFileError& e) {
    throw MeshError(e.what());
  }
  const std::vector<std::string> libraries = check_numbers(path, text);
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, std::string(), config)) {
    const std::string why = tidy(reader.Error());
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
        // What the file's text could not show (a value tinyobjloader made of a word).
        auto finite = [](const auto& v) {
          for (int k = 0; k < v.length(); ++k)
            if (!std::isfinite(v[k]) || std::fabs(v[k]) > kMeshCoordMax) return false;
          return true;
        };
        if (!finite(d.position) || !finite(d.normal) || !finite(d.texcoord))
          throw MeshError(where() + ": vertex " + std::to_string(ix.vertex_index + 1) +
                          " has a value that is not a finite number within +-" + std::to_string(long(kMeshCoordMax)));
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
  for (const std::string& lib : libraries)
    warnings_ += (warnings_.empty() ? "" : "\n") + std::string("material library ") + lib +
                 " not read (rastersim takes no materials from a mesh)";
}

}  // namespace rs
