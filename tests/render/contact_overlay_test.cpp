// The inspection overlays built from plain contact data (sim::ContactPoint, no ODE here):
// contact dots and force arrows, the support polygon and the CoM verdict, and what they draw.
#include <gtest/gtest.h>

#include "engine/model/model_loader.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/gl_renderer.h"
#include "render/image_io.h"
#include "render/scene.h"

using namespace grove;
using namespace grove::render;

namespace {

model::ModelSpec humanoid() { return model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml"); }

sim::ContactPoint point(double x, double y, double fz, int body) {
  sim::ContactPoint c;
  c.pos = {x, y, 0.0};
  c.force = {0.0, 0.0, fz};
  c.body = body;
  c.other = -1;
  return c;
}

// Four floor points around (cx, cy), 0.3 x 0.2 m, each carrying a quarter of `weight`.
std::vector<sim::ContactPoint> stance(double cx, double cy, double weight) {
  return {point(cx - 0.15, cy - 0.1, weight / 4, 11), point(cx + 0.15, cy - 0.1, weight / 4, 11),
          point(cx + 0.15, cy + 0.1, weight / 4, 14), point(cx - 0.15, cy + 0.1, weight / 4, 14)};
}

}  // namespace

TEST(ContactOverlay, ForcesBecomeArrowsScaledByBodyWeight) {
  const auto spec = humanoid();
  const auto states = defined_pose_states(spec);
  const Scene plain = build_scene(spec, states);
  SceneOptions o;
  const double weight = plain.mass * 9.81;
  o.contact_points = stance(plain.com.x(), plain.com.y(), weight);
  o.contact_forces = true;
  o.force_length = 2.0f;
  const Scene s = build_scene(spec, states, o);
  ASSERT_EQ(s.overlays.arrows.size(), 4u);
  EXPECT_EQ(s.overlays.markers.size(), 4u);  // a dot per point
  for (const Arrow& a : s.overlays.arrows) {
    // A quarter of the weight at 2 m per body weight: 0.5 m, straight up from the point.
    EXPECT_NEAR((a.to - a.from).norm(), 0.5f, 1e-3f);
    EXPECT_GT(a.to.z(), a.from.z());
    EXPECT_TRUE(a.tip);
  }
  // A zero force draws a dot but no arrow.
  o.contact_points = {point(0, 0, 0.0, 11)};
  EXPECT_TRUE(build_scene(spec, states, o).overlays.arrows.empty());
}

TEST(ContactOverlay, SupportPolygonJudgesTheCentreOfMass) {
  const auto spec = humanoid();
  const auto states = defined_pose_states(spec);
  const Scene plain = build_scene(spec, states);
  SceneOptions o;
  o.support_polygon = true;
  // Feet around the CoM: supported, a green polygon.
  o.contact_points = stance(plain.com.x(), plain.com.y(), 100.0);
  const Scene in = build_scene(spec, states, o);
  EXPECT_EQ(in.support.size(), 4u);
  EXPECT_TRUE(in.com_supported);
  ASSERT_EQ(in.overlays.polygons.size(), 1u);
  EXPECT_GT(in.overlays.polygons[0].rgba.y(), in.overlays.polygons[0].rgba.x());
  // Feet 0.5 m in front of it: not supported, red.
  o.contact_points = stance(plain.com.x() + 0.5, plain.com.y(), 100.0);
  const Scene out = build_scene(spec, states, o);
  EXPECT_FALSE(out.com_supported);
  ASSERT_EQ(out.overlays.polygons.size(), 1u);
  EXPECT_GT(out.overlays.polygons[0].rgba.x(), out.overlays.polygons[0].rgba.y());
  // Contacts off the floor (a hand on a wall at 1 m) are not support.
  o.contact_points = {point(0, 0, 10.0, 5)};
  o.contact_points[0].pos[2] = 1.0;
  EXPECT_TRUE(build_scene(spec, states, o).support.empty());
  // Nothing given: no polygon, no verdict.
  EXPECT_TRUE(plain.support.empty());
  EXPECT_FALSE(plain.com_supported);
}

TEST(ContactOverlay, ArrowsAndPolygonReachThePixels) {
  const auto spec = humanoid();
  const auto states = defined_pose_states(spec);
  const Scene plain = build_scene(spec, states);
  SceneOptions o;
  o.contact_points = stance(plain.com.x(), plain.com.y(), plain.mass * 9.81);
  o.contact_forces = true;
  o.support_polygon = true;
  const Scene with = build_scene(spec, states, o);
  auto ctx = create_offscreen_context();
  GlRenderer r(*ctx);
  for (Style style : {Style::Sim, Style::Studio}) {
    const CameraPose cam = track_camera(plain, 1.0f);
    const auto a = r.render_image(with, cam, style, 128, 128);
    const auto b = r.render_image(plain, cam, style, 128, 128);
    EXPECT_GT(compare_images(a, b).differing_fraction, 0.004) << to_string(style);
  }
}
