// Checks on a tessellation shared by the host's geometry tests: winding about
// the vertex normals, closedness, the enclosed volume.
#pragma once

#include "host/param_surface.hpp"

#include <gtest/gtest.h>

#include <map>
#include <tuple>
#include <utility>

namespace rs::test {

// Every non-degenerate triangle is counter-clockwise about its vertex normals
// (the rule of ParamSurface::Create's comment).
inline void expect_ccw_about_normals(const Geometry& g) {
  const auto& vtx = g.vertices();
  int checked = 0;
  for (std::size_t k = 0; k < vtx.size(); k += 3) {
    const glm::vec3 n = glm::cross(vtx[k + 1].position - vtx[k].position, vtx[k + 2].position - vtx[k].position);
    if (glm::length(n) < 1e-6f) continue;
    EXPECT_GT(glm::dot(n, vtx[k].normal + vtx[k + 1].normal + vtx[k + 2].normal), 0.0f) << "triangle " << k / 3;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// Closed and consistently oriented: each directed edge between two distinct
// positions appears once, and its reverse once (bit-exact positions), so
// every edge is shared by exactly two triangles. Triangles with two equal
// corners (a pole, a collapsed end) are skipped.
inline void expect_closed(const Geometry& g) {
  using Key = std::tuple<float, float, float>;
  auto key = [](const glm::vec3& p) { return Key{p.x, p.y, p.z}; };
  std::map<std::pair<Key, Key>, int> directed;
  const auto& vtx = g.vertices();
  for (std::size_t k = 0; k < vtx.size(); k += 3) {
    const Key a = key(vtx[k].position), b = key(vtx[k + 1].position), c = key(vtx[k + 2].position);
    if (a == b || b == c || c == a) continue;
    ++directed[{a, b}];
    ++directed[{b, c}];
    ++directed[{c, a}];
  }
  EXPECT_FALSE(directed.empty());
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    const auto rev = directed.find({edge.second, edge.first});
    ASSERT_NE(rev, directed.end()) << "open edge";
    EXPECT_EQ(rev->second, 1);
  }
}

// The volume a closed mesh encloses, by the divergence theorem: the sum of
// the signed tetrahedra (origin, a, b, c). Positive when the triangles are
// counter-clockwise seen from outside.
inline double signed_volume(const Geometry& g) {
  const auto& vtx = g.vertices();
  double vol = 0.0;
  for (std::size_t k = 0; k < vtx.size(); k += 3) {
    const glm::dvec3 a(vtx[k].position), b(vtx[k + 1].position), c(vtx[k + 2].position);
    vol += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return vol;
}

}  // namespace rs::test
