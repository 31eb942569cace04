#pragma once
/// @file
/// RGBA8 frames to a video file through FFmpeg's libraries (libavformat, libavcodec, libswscale):
/// FILE.mp4 is H.264, FILE.webm is VP9. The file is written to a temporary name beside it and
/// renamed over it by finish(), so a failed or abandoned video leaves no partial file.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "skitter/video/error.hpp"

namespace skitter::video {

enum class Codec { kH264, kVp9 };

/// The codec a file name asks for by its extension (.mp4: H.264, .webm: VP9, any case);
/// nullopt for any other.
std::optional<Codec> codec_for(const std::filesystem::path& file);

/// The name of the FFmpeg encoder write would use for the codec (libx264, libvpx-vp9, or another
/// encoder of that codec), or an empty string when this FFmpeg has none.
std::string encoder_for(Codec codec);

/// FFmpeg logs to stderr, process-wide (encoder banners, statistics, and its own account of every
/// failure); a VideoWriter never changes that. A program that reports VideoWriter's errors itself
/// calls this once to silence FFmpeg's log.
void silence_ffmpeg_log();

struct VideoDesc {
  std::filesystem::path file;  ///< .mp4 or .webm
  std::uint32_t width = 0;     ///< pixels, even (4:2:0 chroma), at most 8192
  std::uint32_t height = 0;    ///< pixels, even, at most 8192
  double fps = 30.0;           ///< frames per second, (0, 1000]
};

/// One video being written. Not thread-safe: one thread writes its frames.
class VideoWriter {
 public:
  /// Opens the encoder and the temporary file. Throws video::Error for a desc it cannot use
  /// (unknown extension, no encoder, odd or zero size, bad fps) and core::WriteError when the
  /// file cannot be created.
  explicit VideoWriter(const VideoDesc& desc);
  /// Unfinished, it removes the temporary file: the target is never left half written.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes one frame: width * height RGBA8 pixels, rows top to bottom. Allocates nothing on the
  /// C++ heap (FFmpeg's buffers are its own). Throws video::Error for a wrong byte count or an
  /// encoder failure, core::WriteError for a failed write; after a throw the writer is unusable.
  void write_frame(std::span<const std::uint8_t> rgba);
  /// Drains the encoder, writes the container's trailer, closes the file and renames it over the
  /// target. Throws like write_frame (the temporary file is then removed).
  void finish();

  int frames() const;
  /// The FFmpeg encoder in use, e.g. "libx264".
  const std::string& encoder() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skitter::video
