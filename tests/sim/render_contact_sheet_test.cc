// Contact sheets: frames spread from the episode's start to its outcome (not into the held
// copies of the outcome), tiled in a grid with each tile's pixels intact.
#include <gtest/gtest.h>

#include "sim/render/contact_sheet.h"

namespace ropras3::sim::render {
namespace {

EpisodeTrace trace_of(int moving, int held) {
  EpisodeTrace t;
  for (int i = 0; i < moving; ++i) {
    TraceFrame f;
    f.time = 0.1 * i;
    f.qpos = {double(i)};
    t.frames.push_back(f);
  }
  for (int i = 0; i < held; ++i) t.frames.push_back(t.frames.back());
  return t;
}

TEST(ContactSheet, SpreadsFramesFromTheStartToTheOutcome) {
  const EpisodeTrace t = trace_of(11, 60);
  EXPECT_EQ(shown_frames(t), 11);
  EXPECT_EQ(evenly_spread(t, 6), (std::vector<int>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(evenly_spread(t, 1), (std::vector<int>{10}));  // a still: the outcome
  EXPECT_EQ(shown_frames(trace_of(1, 5)), 1);
  EXPECT_TRUE(evenly_spread(EpisodeTrace{}, 6).empty());
}

TEST(ContactSheet, TilesImagesInAGrid) {
  std::vector<Image> tiles;
  for (int k = 0; k < 5; ++k) {
    Image img;
    img.width = 4;
    img.height = 3;
    img.rgb.assign(4 * 3 * 3, std::uint8_t(50 * k + 10));
    tiles.push_back(img);
  }
  const Image sheet = tile(tiles, 3, 2);
  EXPECT_EQ(sheet.width, 3 * 4 + 4 * 2);
  EXPECT_EQ(sheet.height, 2 * 3 + 3 * 2);
  EXPECT_EQ(sheet.at(2, 2)[0], 10);                   // tile 0's top left
  EXPECT_EQ(sheet.at(2 + 2 * 6, 2)[1], 110);          // tile 2: third column
  EXPECT_EQ(sheet.at(2 + 6 + 3, 2 + 5 + 2)[2], 210);  // tile 4: second row, second column
  EXPECT_EQ(sheet.at(0, 0)[0], 40);                   // the gap
  EXPECT_EQ(sheet.at(sheet.width - 3, sheet.height - 3)[0], 40);  // the empty sixth cell
}

}  // namespace
}  // namespace ropras3::sim::render
