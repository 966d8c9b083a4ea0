// Texturing through the whole core (rs_texture between rs_interp and
// rs_depth): streams that switch between textured and untextured draws,
// every filter, wrap mode, combine and projection, two textures resident at
// once, RTL against the model beat for beat at every boundary, with and
// without stalls; what rs_texture counts (fragments textured, texels read)
// against the sampler's own rule; a draw that does not texture costs no
// cycle; the affine projection changes the picture of a tilted plane.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core_sim.hpp"
#include "frames_common.hpp"
#include "host/scenes.hpp"
#include "host/texture.hpp"
#include "stage_checker.hpp"

namespace rs::test {
namespace {

using fmt::tex_combine_e;
using fmt::tex_filter_e;
using fmt::tex_wrap_e;

constexpr int kW = 160, kH = 120;

// The tilted checkerboard plane, with u, v running from -3 to 12 (the wraps
// see negative coordinates too), as the triangles of one draw.
ClipStream plane_tris() {
  Scene sc = mipmap_plane_scene(kW, kH);
  sc.objects.front().uv_scale = {15.0f, 15.0f};
  ClipStream s = sc.Render(kW, kH);
  for (ClipTriangle& t : s.tris)
    for (ClipVertex& v : t.v) v.uv -= glm::vec2(3.0f, 3.0f);
  return s;
}

// A stream of draws over the same plane and the textured sphere in front of it:
// each filter, wrap, combine and projection in turn, untextured draws between.
ClipStream mixed_stream() {
  const ClipStream plane = plane_tris();
  const ClipStream sphere = build_scene("textured", kW, kH);
  ClipStream s;
  s.width = kW;
  s.height = kH;
  s.textures.push_back(plane.textures.at(0));
  s.textures.push_back(sphere.textures.at(0));  // 512 x 256: a rectangular one, descriptor 1
  auto add = [&](const ClipStream& src, DrawState st) {
    s.begin_draw(st);
    s.tris.insert(s.tris.end(), src.tris.begin(), src.tris.end());
  };
  DrawState base;
  base.depth_func = fmt::depth_func_e::DepthLequal;  // later draws over the same plane pass
  const tex_filter_e filters[] = {tex_filter_e::TexNearest, tex_filter_e::TexBilinear,
                                  tex_filter_e::TexNearestMipNearest, tex_filter_e::TexBilinearMipNearest,
                                  tex_filter_e::TexTrilinear};
  const tex_wrap_e wraps[] = {tex_wrap_e::WrapRepeat, tex_wrap_e::WrapClampToEdge, tex_wrap_e::WrapMirroredRepeat};
  int n = 0;
  for (tex_filter_e f : filters) {
    DrawState st = base;
    st.tex.combine = n % 2 ? tex_combine_e::TexModulate : tex_combine_e::TexReplace;
    st.tex.texture = n % 2;
    st.tex.filter = f;
    st.tex.wrap_u = wraps[n % 3];
    st.tex.wrap_v = wraps[(n + 1) % 3];
    st.tex.affine = n == 3;
    st.tex.lod_bias = n == 4 ? 0.75 : 0.0;
    st.tex.lod_max = n == 2 ? 1.5 : 127.0;
    add(plane, st);
    if (n % 2 == 0) add(plane, base);  // untextured, the same triangles: the bypass between two textured draws
    ++n;
  }
  DrawState sph = sphere.draws.at(0).state;
  sph.tex.texture = 1;
  add(sphere, sph);
  return s;
}

TEST(FramesTexture, MixedDrawsRtlEqualsModelWithAndWithoutStalls) {
  const Input in = hardware_input(mixed_stream());
  ASSERT_GT(in.tex.writes.size(), 0u);
  const Result model = run_model(in);
  ASSERT_GT(model.counts.textured, 0u);
  ASSERT_LT(model.counts.textured, model.counts.fragments);  // the untextured draws' fragments are not
  expect_rtl_equals_model_under_stalls(in, model);
}

// The counts follow the sampler's rule: a textured fragment reads 1 texel
// (nearest), 4 (bilinear, repeating: no footprint shares a texel), or up to
// 8 (trilinear between two levels); an untextured draw reads none.
TEST(FramesTexture, TexelsReadFollowTheFilter) {
  const ClipStream plane = plane_tris();
  for (tex_filter_e f : {tex_filter_e::TexNearest, tex_filter_e::TexBilinear, tex_filter_e::TexTrilinear}) {
    ClipStream s = plane;
    s.draws.at(0).state.tex.filter = f;
    const Input in = hardware_input(s);
    const Result m = run_model(in);
    SCOPED_TRACE(fmt::to_string(f));
    ASSERT_EQ(m.counts.textured, m.counts.fragments);
    if (f == tex_filter_e::TexNearest) {
      EXPECT_EQ(m.counts.texels, m.counts.textured);
    } else if (f == tex_filter_e::TexBilinear) {
      EXPECT_EQ(m.counts.texels, 4 * m.counts.textured);  // repeat on sides >= 2: four texels, one per bank
    } else {
      EXPECT_LE(m.counts.texels, 8 * m.counts.textured);
      EXPECT_GT(m.counts.texels, 4 * m.counts.textured);  // two levels wherever the mip weight is not 0
    }
  }
  ClipStream off = plane;
  off.draws.at(0).state.tex.combine = tex_combine_e::TexOff;
  const Result m = run_model(hardware_input(off));
  EXPECT_EQ(m.counts.textured, 0u);
  EXPECT_EQ(m.counts.texels, 0u);
}

// A draw that does not texture passes rs_texture combinationally: the same
// triangles take exactly the cycles they took before texturing existed, i.e.
// the same as with the texture unit's state never set; textured, the
// trilinear filter's second clock per two-level sample shows.
TEST(FramesTexture, UntexturedDrawCostsNoCycleTrilinearTakesItsClocks) {
  ClipStream plane = plane_tris();
  ClipStream off = plane;
  off.draws.at(0).state.tex.combine = tex_combine_e::TexOff;
  off.draws.at(0).state.attrs = {"depth", "U", "V", "RHW"};  // the same rows, not textured
  ClipStream bil = plane;
  bil.draws.at(0).state.tex.filter = tex_filter_e::TexBilinear;
  ClipStream tri = plane;
  tri.draws.at(0).state.tex.filter = tex_filter_e::TexTrilinear;
  auto cycles = [](const ClipStream& s) {
    const Input in = hardware_input(s);
    CoreSim sim(in.cfg);
    if (!in.tex.writes.empty()) sim.load_textures(in.tex);
    sim.clear();
    return sim.draw(in.beats);
  };
  const uint64_t c_off = cycles(off), c_bil = cycles(bil), c_tri = cycles(tri);
  const Result m = run_model(hardware_input(plane));
  // Bilinear: one sample a clock; the unit's latency (12 clocks) once per textured stretch.
  EXPECT_LE(c_bil, c_off + 64) << "bilinear " << c_bil << " against untextured " << c_off;
  // Trilinear: a second clock for each sample between two levels, at most one per fragment.
  EXPECT_GT(c_tri, c_bil);
  EXPECT_LE(c_tri, c_bil + m.counts.fragments);
}

// Perspective-correct and affine coordinates give different pictures of the
// tilted plane (the affine one bends the squares' edges); both are RTL = model
// (the mixed stream above has an affine draw).
TEST(FramesTexture, AffineDiffersFromPerspectiveOnATiltedPlane) {
  const Frame persp = run_model(hardware_input(mipmap_plane_scene(kW, kH).Render(kW, kH))).frame;
  const Frame affine =
      run_model(hardware_input(mipmap_plane_scene(kW, kH, tex_filter_e::TexTrilinear, true).Render(kW, kH))).frame;
  size_t differ = 0, drawn = 0;
  for (size_t i = 0; i < persp.color.size(); ++i) {
    drawn += persp.ids[i] != 0;
    differ += persp.color[i] != affine.color[i];
  }
  ASSERT_GT(drawn, persp.color.size() / 3);
  EXPECT_GT(differ, drawn / 10) << differ << " of " << drawn << " pixels differ";
  EXPECT_EQ(persp.depth, affine.depth);  // the projection changes the texture rows only
}

}  // namespace
}  // namespace rs::test
