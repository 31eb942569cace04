#include "contact_sheet.hpp"

#include <algorithm>

namespace skitter::game {

namespace {
constexpr std::uint32_t kGap = 2;
}

ContactSheet::ContactSheet(std::uint32_t thumb_width, std::uint32_t columns)
    : thumb_width_(std::max(thumb_width, 1u)), columns_(std::max(columns, 1u)) {}

void ContactSheet::add(const render::RgbaImage& frame) {
  if (frame.width == 0 || frame.height == 0) return;
  const std::uint32_t w = std::min(thumb_width_, frame.width);
  const std::uint32_t h =
      std::max(1u, static_cast<std::uint32_t>(std::uint64_t(frame.height) * w / frame.width));
  render::RgbaImage t{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  for (std::uint32_t y = 0; y < h; ++y) {
    const std::uint32_t y0 = std::uint32_t(std::uint64_t(y) * frame.height / h);
    const std::uint32_t y1 =
        std::max(y0 + 1, std::uint32_t(std::uint64_t(y + 1) * frame.height / h));
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::uint32_t x0 = std::uint32_t(std::uint64_t(x) * frame.width / w);
      const std::uint32_t x1 =
          std::max(x0 + 1, std::uint32_t(std::uint64_t(x + 1) * frame.width / w));
      std::uint32_t sum[4] = {0, 0, 0, 0};
      for (std::uint32_t sy = y0; sy < y1; ++sy) {
        for (std::uint32_t sx = x0; sx < x1; ++sx) {
          const std::uint8_t* p = &frame.pixels[(std::size_t(sy) * frame.width + sx) * 4];
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      }
      const std::uint32_t n = (y1 - y0) * (x1 - x0);
      for (int c = 0; c < 4; ++c)
        t.pixels[(std::size_t(y) * w + x) * 4 + c] = std::uint8_t((sum[c] + n / 2) / n);
    }
  }
  thumbs_.push_back(std::move(t));
}

render::RgbaImage ContactSheet::compose() const {
  if (thumbs_.empty()) return {};
  std::uint32_t cell_w = 0, cell_h = 0;
  for (const auto& t : thumbs_) {
    cell_w = std::max(cell_w, t.width);
    cell_h = std::max(cell_h, t.height);
  }
  const auto count = static_cast<std::uint32_t>(thumbs_.size());
  const std::uint32_t cols = std::min(columns_, count);
  const std::uint32_t rows = (count + cols - 1) / cols;
  render::RgbaImage sheet;
  sheet.width = cols * cell_w + (cols + 1) * kGap;
  sheet.height = rows * cell_h + (rows + 1) * kGap;
  sheet.pixels.assign(std::size_t(sheet.width) * sheet.height * 4, 0);
  for (std::size_t i = 3; i < sheet.pixels.size(); i += 4)
    sheet.pixels[i] = 255;  // opaque black gaps
  for (std::uint32_t i = 0; i < count; ++i) {
    const render::RgbaImage& t = thumbs_[i];
    const std::uint32_t ox = kGap + (i % cols) * (cell_w + kGap);
    const std::uint32_t oy = kGap + (i / cols) * (cell_h + kGap);
    for (std::uint32_t y = 0; y < t.height; ++y) {
      std::copy_n(&t.pixels[std::size_t(y) * t.width * 4], std::size_t(t.width) * 4,
                  &sheet.pixels[(std::size_t(oy + y) * sheet.width + ox) * 4]);
    }
  }
  return sheet;
}

int contact_sheet_stride(int frames, int target_thumbnails) {
  if (frames <= 0 || target_thumbnails <= 0) return 1;
  return std::max(1, (frames + target_thumbnails - 1) / target_thumbnails);
}

}  // namespace skitter::game
