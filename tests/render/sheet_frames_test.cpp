// Which frames a contact sheet shows (app/media/trajectory_video.h sheet_frames): evenly
// spaced, plus a jump's highest frame when the root body leaves its first height.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "app/media/trajectory_video.h"
#include "engine/model/body_state.h"

namespace grove::render {
namespace {

// n frames of one body whose root height is z(f).
template <class Z>
std::vector<std::vector<float>> trajectory(size_t n, Z z) {
  std::vector<std::vector<float>> frames(n, std::vector<float>(model::kBodyStateWidth, 0.0f));
  for (size_t f = 0; f < n; ++f) frames[f][model::body_index(0, model::body_state::kPos + 2)] = z(f);
  return frames;
}

TEST(SheetFrames, StandingGetsTwelveEvenlySpacedCells) {
  const auto frames = trajectory(300, [](size_t f) { return 0.975f + 0.02f * static_cast<float>(f % 7) / 7.0f; });
  const SheetFrames s = sheet_frames(frames, 1);
  ASSERT_EQ(s.frames.size(), 12u);
  for (size_t i = 0; i < 12; ++i) EXPECT_EQ(s.frames[i], i * 25);
  EXPECT_EQ(s.peak, static_cast<size_t>(-1)) << "a 2 cm bob is not a flight";
}

TEST(SheetFrames, AJumpsHighestFrameReplacesTheNearestCell) {
  // A 0.25 s flight at 30 Hz (frames 133..147), 0.09 m high at frame 140: between cells 125 and 150.
  const auto frames = trajectory(300, [](size_t f) {
    const float d = std::abs(static_cast<float>(f) - 140.0f);
    return 0.975f + (d < 7.5f ? 0.09f * (1.0f - d / 7.5f) : 0.0f);
  });
  const SheetFrames s = sheet_frames(frames, 1);
  ASSERT_EQ(s.frames.size(), 12u) << "still twelve cells";
  EXPECT_EQ(s.peak, 140u);
  EXPECT_NE(std::find(s.frames.begin(), s.frames.end(), 140u), s.frames.end());
  EXPECT_EQ(std::find(s.frames.begin(), s.frames.end(), 150u), s.frames.end()) << "the nearest cell gave way";
  EXPECT_NE(std::find(s.frames.begin(), s.frames.end(), 125u), s.frames.end());
  EXPECT_TRUE(std::is_sorted(s.frames.begin(), s.frames.end()));
}

TEST(SheetFrames, OnlyRenderedFramesAndSmallRisesChangeNothing) {
  const auto low = trajectory(300, [](size_t f) { return f == 140 ? 1.0f : 0.975f; });  // 2.5 cm
  EXPECT_EQ(sheet_frames(low, 1).peak, static_cast<size_t>(-1));
  const auto high = trajectory(300, [](size_t f) { return f == 141 || f == 142 ? 1.1f : 0.975f; });
  const SheetFrames s = sheet_frames(high, 2);  // frame 141 is not rendered, 142 is
  EXPECT_EQ(s.peak, 142u);
  for (size_t f : s.frames) EXPECT_EQ(f % 2, 0u);
  EXPECT_TRUE(sheet_frames({}, 1).frames.empty());
}

}  // namespace
}  // namespace grove::render
