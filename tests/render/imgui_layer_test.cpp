// ImGuiLayer over offscreen frames: ImGui's draw data lands on top of the scene (the render pass
// loads the scene's colour and blends over it), only when ImGui::Render() ran this frame, and all
// of it validation clean (the fixture fails on any validation message).

#include "skitter/render/imgui_layer.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdlib>
#include <stdexcept>

#include "render_fixture.hpp"
#include "skitter/render/scene.hpp"

namespace skitter::render {
namespace {

using testing::RenderTest;

class ImGuiLayerTest : public RenderTest {
 protected:
  // An empty scene cleared to pure blue.
  Scene blue_scene() const {
    Scene scene;
    scene.clear_color = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
    return scene;
  }
};

// A filled rectangle from ImGui's foreground list, in pixels:
//
//   (16,16) +--------+
//           |  red   |        everything else: the scene's blue
//           +--------+ (48,40)
//
// Pixel (x, y) covers [x, x+1) x [y, y+1): pixels 16..47 by 16..39 are inside.
void draw_rect(ImGuiLayer& layer, ImU32 colour) {
  layer.new_frame(glm::uvec2(128), 1.0f / 30.0f);  // RenderTest::kSize
  ImGui::NewFrame();
  ImGui::GetForegroundDrawList()->AddRectFilled(ImVec2(16, 16), ImVec2(48, 40), colour);
  ImGui::Render();
}

bool near(int a, int b, int tolerance) {
  return std::abs(a - b) <= tolerance;
}

TEST_F(ImGuiLayerTest, DrawsImGuiOverTheScene) {
  ImGuiLayer layer(*renderer, *target);
  draw_rect(layer, IM_COL32(255, 0, 0, 255));
  ASSERT_TRUE(renderer->draw(*target, blue_scene(), &layer));
  const RgbaImage image = target->read_pixels();
  for (auto [x, y] : {std::pair{16u, 16u}, {47u, 39u}, {30u, 28u}}) {
    const auto p = image.at(x, y);
    EXPECT_EQ(int(p.r), 255) << x << "," << y;
    EXPECT_EQ(int(p.g), 0);
    EXPECT_EQ(int(p.b), 0);
  }
  for (auto [x, y] : {std::pair{15u, 16u}, {48u, 39u}, {47u, 40u}, {100u, 100u}}) {
    const auto p = image.at(x, y);
    EXPECT_EQ(int(p.r), 0) << x << "," << y;
    EXPECT_EQ(int(p.b), 255) << x << "," << y;
  }
}

TEST_F(ImGuiLayerTest, BlendsOverTheScenesColourInsteadOfClearingIt) {
  ImGuiLayer layer(*renderer, *target);
  // Half-transparent red over blue: alpha blending gives 0.5 * red + 0.5 * blue.
  draw_rect(layer, IM_COL32(255, 0, 0, 128));
  ASSERT_TRUE(renderer->draw(*target, blue_scene(), &layer));
  const auto p = target->read_pixels().at(30, 28);
  const int expected_r = 128, expected_b = 255 - 128;  // alpha 128/255
  EXPECT_TRUE(near(p.r, expected_r, 2)) << int(p.r);
  EXPECT_TRUE(near(p.b, expected_b, 2)) << int(p.b);
  EXPECT_EQ(int(p.g), 0);
}

TEST_F(ImGuiLayerTest, AFrameWithoutImGuiRenderDrawsOnlyTheScene) {
  ImGuiLayer layer(*renderer, *target);
  draw_rect(layer, IM_COL32(255, 0, 0, 255));
  ASSERT_TRUE(renderer->draw(*target, blue_scene(), &layer));
  // The next UI frame ends without Render(): there is no draw data for it.
  layer.new_frame(glm::uvec2(kSize), 1.0f / 30.0f);
  ImGui::NewFrame();
  ImGui::EndFrame();
  ASSERT_TRUE(renderer->draw(*target, blue_scene(), &layer));
  const auto p = target->read_pixels().at(30, 28);
  EXPECT_EQ(int(p.r), 0);
  EXPECT_EQ(int(p.b), 255);
}

TEST_F(ImGuiLayerTest, ANullOverlayDrawsOnlyTheScene) {
  ImGuiLayer layer(*renderer, *target);
  draw_rect(layer, IM_COL32(255, 0, 0, 255));
  ASSERT_TRUE(renderer->draw(*target, blue_scene(), nullptr));
  const auto p = target->read_pixels().at(30, 28);
  EXPECT_EQ(int(p.r), 0);
  EXPECT_EQ(int(p.b), 255);
}

TEST_F(ImGuiLayerTest, OverManyFramesStaysCleanAndCorrect) {
  // More frames than the backend's buffer ring and the renderer's frames in flight.
  ImGuiLayer layer(*renderer, *target);
  for (int i = 0; i < 6; ++i) {
    draw_rect(layer, IM_COL32(255, 0, 0, 255));
    ASSERT_TRUE(renderer->draw(*target, blue_scene(), &layer));
  }
  EXPECT_EQ(int(target->read_pixels().at(30, 28).r), 255);
}

TEST_F(ImGuiLayerTest, ASecondLayerAtATimeIsRefused) {
  ImGuiLayer layer(*renderer, *target);
  EXPECT_THROW(ImGuiLayer(*renderer, *target), std::logic_error);
  // The first one is unharmed.
  draw_rect(layer, IM_COL32(255, 0, 0, 255));
  ASSERT_TRUE(renderer->draw(*target, blue_scene(), &layer));
  EXPECT_EQ(int(target->read_pixels().at(30, 28).r), 255);
}

TEST_F(ImGuiLayerTest, ALayerCanBeMadeAgainAfterTheFirstIsGone) {
  { ImGuiLayer first(*renderer, *target); }
  ImGuiLayer second(*renderer, *target);
  draw_rect(second, IM_COL32(255, 0, 0, 255));
  ASSERT_TRUE(renderer->draw(*target, blue_scene(), &second));
  EXPECT_EQ(int(target->read_pixels().at(30, 28).r), 255);
}

}  // namespace
}  // namespace skitter::render
