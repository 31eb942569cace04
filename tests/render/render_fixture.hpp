#pragma once
// A validated device, a renderer and an offscreen target per test; the test fails on any
// validation warning or error, including the leak reports sent while everything shuts down.

#include <gtest/gtest.h>

#include <memory>
#include <optional>

#include "skitter/render/device.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/renderer.hpp"
#include "skitter/render/validation_counter.hpp"

namespace skitter::render::testing {

class RenderTest : public ::testing::Test {
 protected:
  static constexpr std::uint32_t kSize = 128;

  void SetUp() override { make(kSize, kSize); }

  void make(std::uint32_t width, std::uint32_t height, DeviceDesc desc = {}) {
    target.reset();
    renderer.reset();
    device.reset();
    desc.validation = true;
    desc.validation_counter = &counter;
    device = std::make_unique<Device>(desc);
    renderer = std::make_unique<Renderer>(*device);
    target = std::make_unique<OffscreenTarget>(*device, width, height);
  }

  void TearDown() override {
    target.reset();
    renderer.reset();
    device.reset();
    EXPECT_EQ(counter.errors(), 0u) << problems();
    EXPECT_EQ(counter.warnings(), 0u) << problems();
  }

  std::string problems() const {
    std::string all;
    for (const std::string& p : counter.problems()) all += p + "\n";
    return all;
  }

  RgbaImage render(const Scene& scene) {
    EXPECT_TRUE(renderer->draw(*target, scene));
    return target->read_pixels();
  }

  std::string driver() const { return device->info().driver_slug; }

  ValidationCounter counter;
  std::unique_ptr<Device> device;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<OffscreenTarget> target;
};

}  // namespace skitter::render::testing
