#pragma once
// A contact sheet: every k-th frame of a run, scaled down and laid out in a grid, to see a whole
// headless run at a glance.

#include <cstdint>
#include <vector>

#include "skitter/render/image.hpp"

namespace skitter::game {

class ContactSheet {
 public:
  // Thumbnails `thumb_width` wide (height keeps the aspect), `columns` to a row.
  ContactSheet(std::uint32_t thumb_width, std::uint32_t columns);

  // Box-filters the frame down to a thumbnail and keeps it.
  void add(const render::RgbaImage& frame);
  // The grid, rows filled left to right, with a 2 px dark gap between thumbnails. Empty (0 x 0)
  // when nothing was added.
  render::RgbaImage compose() const;
  std::size_t size() const { return thumbs_.size(); }

 private:
  std::uint32_t thumb_width_;
  std::uint32_t columns_;
  std::vector<render::RgbaImage> thumbs_;
};

// Every how many frames a sheet of about `target_thumbnails` takes from a run of `frames`.
int contact_sheet_stride(int frames, int target_thumbnails = 16);

}  // namespace skitter::game
