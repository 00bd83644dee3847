// First light: both styles render the fixture off-screen.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "render/camera.h"
#include "render/gl_renderer.h"
#include "render/image_io.h"
#include "render/mannequin_builder.h"
#include "tests/render/fixtures.h"

using namespace grove::render;

TEST(RenderSmoke, BuildMannequinFromFixtureWhenAsked) {
  const char* out = std::getenv("GROVE_BUILD_FIXTURE_MANNEQUIN");
  if (!out) GTEST_SKIP() << "set GROVE_BUILD_FIXTURE_MANNEQUIN=path.gltf to write a mannequin from the fixture";
  auto spec = fixtures::humanoid15_fixture();
  MannequinMesh m = build_mannequin(spec);
  EXPECT_GT(m.indices.size(), 3000u);
  Scene bind = build_scene(spec, defined_pose_states(spec));
  write_gltf(m, bind.bones, out);
  MannequinMesh back = load_mannequin(out);
  EXPECT_EQ(back.vertex_count(), m.vertex_count());
  EXPECT_EQ(back.bone_names.size(), 15u);
}

TEST(RenderSmoke, BothStyles) {
  auto ctx = create_offscreen_context();
  GlRenderer r(*ctx);
  auto spec = fixtures::humanoid15_fixture();
  for (int pose = 0; pose < 2; ++pose) {
    Scene scene = build_scene(spec, pose ? fixtures::posed_states(spec) : defined_pose_states(spec));
    for (const char* cam : {"free", "track", "side"}) {
      CameraPose c = resolve_camera(cam, 0, spec, scene);
      for (Style s : {Style::Sim, Style::Studio}) {
        auto img = r.render_image(scene, c, s, 320, 320);
        write_png(std::string("/tmp/grove_render/") + to_string(s) + "_" + cam + "_" + std::to_string(pose) + ".png", img);
      }
    }
  }
}
