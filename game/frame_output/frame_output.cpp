#include "frame_output.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace skitter::frames {

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

FrameOutput::FrameOutput(const FrameOutputDesc& desc) : desc_(desc) {
  const int count = discards() ? 1 : std::max(desc_.buffers, 2);
  buffers_.resize(std::size_t(count));
  for (render::RgbaImage& b : buffers_) {
    b.width = desc_.width;
    b.height = desc_.height;
    b.pixels.resize(std::size_t(desc_.width) * desc_.height * 4);
  }
  if (desc_.video) {
    // The tools report every failure in one line of their own.
    video::silence_ffmpeg_log();
    video_.emplace(video::VideoDesc{*desc_.video, desc_.width, desc_.height, desc_.fps});
  }
  if (desc_.png_dir) {
    // Room for the longest name (frame numbers of up to 10 digits), so no frame grows it.
    png_path_ = (*desc_.png_dir / "").string();
    png_path_.reserve(png_path_.size() + 32);
  }
  if (!discards()) writer_ = std::thread([this] { run_writer(); });
}

FrameOutput::~FrameOutput() {
  {
    // Not finished: the run failed, so the frames still queued are dropped, not written.
    std::lock_guard lock(mutex_);
    stopping_ = true;
    abandoned_ = !finished_;
  }
  queued_changed_.notify_all();
  if (writer_.joinable()) writer_.join();
  // video_'s destructor removes its temporary file unless finish() renamed it.
}

void FrameOutput::rethrow_failure() {
  if (failure_) std::rethrow_exception(failure_);
}

render::RgbaImage& FrameOutput::next_buffer() {
  if (discards()) return buffers_[0];
  std::unique_lock lock(mutex_);
  queued_changed_.wait(lock, [&] { return failure_ || queued_ < int(buffers_.size()); });
  rethrow_failure();
  return buffers_[std::size_t((head_ + queued_) % int(buffers_.size()))];
}

void FrameOutput::submit() {
  if (discards()) {
    ++submitted_;
    return;
  }
  {
    std::lock_guard lock(mutex_);
    rethrow_failure();
    ++queued_;
    ++submitted_;
  }
  queued_changed_.notify_all();
}

void FrameOutput::finish() {
  if (finished_) return;
  finished_ = true;
  if (discards()) return;
  {
    std::unique_lock lock(mutex_);
    queued_changed_.wait(lock, [&] { return failure_ || queued_ == 0; });
    stopping_ = true;
  }
  queued_changed_.notify_all();
  writer_.join();
  rethrow_failure();
  if (video_) {
    const auto start = std::chrono::steady_clock::now();
    video_->finish();
    video_ms_ += ms_since(start);
  }
}

void FrameOutput::run_writer() {
  int frame = 0;
  for (;;) {
    int index = 0;
    {
      std::unique_lock lock(mutex_);
      queued_changed_.wait(lock, [&] { return stopping_ || queued_ > 0; });
      if (queued_ == 0 || abandoned_) return;  // stopping, everything written (or dropped)
      index = head_;
    }
    try {
      write(frame, buffers_[std::size_t(index)]);
    } catch (...) {
      std::lock_guard lock(mutex_);
      failure_ = std::current_exception();
      queued_changed_.notify_all();
      return;
    }
    {
      std::lock_guard lock(mutex_);
      head_ = (head_ + 1) % int(buffers_.size());
      --queued_;
      ++written_;
    }
    queued_changed_.notify_all();
    ++frame;
  }
}

void FrameOutput::write(int frame, const render::RgbaImage& image) {
  if (desc_.png_dir) {
    const auto start = std::chrono::steady_clock::now();
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", frame);
    const std::size_t dir = png_path_.rfind('/') + 1;
    png_path_.replace(dir, std::string::npos, name);
    png_file_.write(png_path_, png_.encode(image));
    png_ms_ += ms_since(start);
  }
  if (video_) {
    const auto start = std::chrono::steady_clock::now();
    video_->write_frame(image.pixels);
    video_ms_ += ms_since(start);
  }
}

}  // namespace skitter::frames
