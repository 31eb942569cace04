#include "contact_sheet.hpp"

#include <gtest/gtest.h>

namespace skitter::game {
namespace {

render::RgbaImage Solid(std::uint32_t w, std::uint32_t h, std::uint8_t v) {
  return render::RgbaImage{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4, v)};
}

TEST(ContactSheet, BoxFiltersFramesDownToThumbnails) {
  // A 4x2 frame whose left half is 0 and right half 200, reduced to 2x1: each thumbnail pixel is
  // the mean of a 2x2 block, so 0 and 200 exactly.
  render::RgbaImage frame = Solid(4, 2, 0);
  for (std::uint32_t y = 0; y < 2; ++y) {
    for (std::uint32_t x = 2; x < 4; ++x) {
      for (int c = 0; c < 4; ++c) frame.pixels[(y * 4 + x) * 4 + c] = 200;
    }
  }
  ContactSheet sheet(2, 4);
  sheet.add(frame);
  const render::RgbaImage out = sheet.compose();
  // One 2x1 thumbnail plus a 2 px gap all around.
  ASSERT_EQ(out.width, 2u + 2 * 2);
  ASSERT_EQ(out.height, 1u + 2 * 2);
  EXPECT_EQ(out.at(2, 2).r, 0);
  EXPECT_EQ(out.at(3, 2).r, 200);
  EXPECT_EQ(out.at(0, 0).r, 0);
  EXPECT_EQ(out.at(0, 0).a, 255);
}

TEST(ContactSheet, LaysThumbnailsOutInRows) {
  ContactSheet sheet(10, 4);
  for (int i = 0; i < 6; ++i) sheet.add(Solid(20, 10, static_cast<std::uint8_t>(10 * (i + 1))));
  const render::RgbaImage out = sheet.compose();
  // 6 thumbnails of 10x5 in rows of 4: 2 rows.
  EXPECT_EQ(out.width, 4 * 10 + 5 * 2u);
  EXPECT_EQ(out.height, 2 * 5 + 3 * 2u);
  EXPECT_EQ(out.at(2 + 5, 2 + 2).r, 10);               // first, top left
  EXPECT_EQ(out.at(2 + 12 * 3 + 5, 2 + 2).r, 40);      // fourth, top right
  EXPECT_EQ(out.at(2 + 12 + 5, 2 + 7 + 2).r, 60);      // sixth, second row
  EXPECT_EQ(ContactSheet(10, 4).compose().width, 0u);  // nothing added
}

TEST(ContactSheet, StrideTakesAboutTheTargetCount) {
  EXPECT_EQ(contact_sheet_stride(240), 15);
  EXPECT_EQ(contact_sheet_stride(24), 2);
  EXPECT_EQ(contact_sheet_stride(5), 1);
  EXPECT_EQ(contact_sheet_stride(0), 1);
}

}  // namespace
}  // namespace skitter::game
