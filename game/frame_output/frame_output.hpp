#pragma once
// Where the headless tools (the game, skitter-view --frames) send their frames: PNGs into a
// folder, a video, both, or nowhere (--discard). Encoding and writing run on a writer thread of
// their own, overlapped with rendering the next frame: the caller reads each frame back into one
// of a fixed pool of buffers allocated up front and hands it over; it waits only when every
// buffer is still queued. The frames go out in the order submitted; the PNG and the video of a
// frame are made from the same buffer.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "skitter/core/atomic_file.hpp"
#include "skitter/render/image.hpp"
#include "skitter/render/png_encoder.hpp"
#include "skitter/video/video_writer.hpp"

namespace skitter::frames {

struct FrameOutputDesc {
  std::uint32_t width = 0, height = 0;
  std::optional<std::filesystem::path> png_dir{};  // frame_0000.png, ... (the folder must exist)
  std::optional<std::filesystem::path> video{};    // .mp4 or .webm
  double fps = 30.0;
  int buffers = 3;  // frames in flight between the caller and the writer thread
};

class FrameOutput {
 public:
  // Opens the video, if any (throws video::Error or core::WriteError), and starts the writer
  // thread when there is anything to write. Neither png_dir nor video: --discard.
  explicit FrameOutput(const FrameOutputDesc& desc);
  // Stops the writer; an unfinished video is removed (finish() was not reached: a failure).
  ~FrameOutput();
  FrameOutput(const FrameOutput&) = delete;
  FrameOutput& operator=(const FrameOutput&) = delete;

  // The buffer to read the next frame into, width x height already (no allocation to fill it).
  // Waits while every buffer is queued. Throws the writer's first failure.
  render::RgbaImage& next_buffer();
  // Queues the buffer next_buffer() returned as the next frame. Throws the writer's first failure.
  void submit();
  // Writes everything queued and finishes the video; throws the writer's first failure (the
  // video is then removed; PNGs already written stay, each whole).
  void finish();

  bool discards() const { return !desc_.png_dir && !desc_.video; }
  // After finish(): the writer thread's time, in milliseconds summed over the frames written.
  double png_ms() const { return png_ms_; }
  double video_ms() const { return video_ms_; }
  // How many frames the writer has written so far (all of them after finish()).
  int frames_written() const { return written_.load(); }
  // The FFmpeg encoder of the video ("libx264", ...); empty without one.
  std::string video_encoder() const { return video_ ? video_->encoder() : std::string(); }

 private:
  void run_writer();
  void write(int frame, const render::RgbaImage& image);
  void rethrow_failure();  // with mutex_ held

  FrameOutputDesc desc_;
  std::vector<render::RgbaImage> buffers_;
  std::optional<video::VideoWriter> video_;
  render::PngEncoder png_;           // used by the writer thread only
  core::AtomicFileWriter png_file_;  // likewise
  std::string png_path_;             // PNG_DIR/frame_NNNN.png, rewritten in place per frame

  std::mutex mutex_;
  std::condition_variable queued_changed_;
  // A ring of buffers: [head_, head_ + queued_) are queued for the writer, oldest first; the
  // caller fills buffers_[(head_ + queued_) % size].
  int head_ = 0;
  int queued_ = 0;
  int submitted_ = 0;
  bool stopping_ = false;
  bool abandoned_ = false;  // destroyed unfinished
  std::exception_ptr failure_;
  std::thread writer_;

  double png_ms_ = 0, video_ms_ = 0;  // written by the writer, read after finish()
  std::atomic<int> written_{0};       // read by frames_written() while the writer runs
  bool finished_ = false;
};

}  // namespace skitter::frames
