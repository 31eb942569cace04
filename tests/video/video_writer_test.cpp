// VideoWriter: the files are read back with libavformat and libavcodec (FFmpeg's decoders, not the
// encoder that wrote them): every frame is there, in order, at the size asked for, and looks like
// what was written within the loss of 4:2:0 YUV and the codec. Failures leave no file.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "process_runner.hpp"
#include "skitter/core/atomic_file.hpp"
#include "skitter/video/video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace skitter::video {
namespace {

namespace fs = std::filesystem;

constexpr std::uint8_t kBackground[3] = {40, 80, 160};
constexpr std::uint8_t kSquare[3] = {230, 200, 30};
constexpr int kSquareSide = 48;

// Frame k: a flat background and a square that moves 4 pixels right per frame.
std::vector<std::uint8_t> test_frame(std::uint32_t width, std::uint32_t height, int k) {
  std::vector<std::uint8_t> rgba(std::size_t(width) * height * 4);
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      const bool in =
          int(x) >= 4 * k && int(x) < 4 * k + kSquareSide && y >= 16 && y < 16 + kSquareSide;
      std::uint8_t* p = &rgba[(std::size_t(y) * width + x) * 4];
      for (int c = 0; c < 3; ++c) p[c] = in ? kSquare[c] : kBackground[c];
      p[3] = 255;
    }
  }
  return rgba;
}

struct Decoded {
  std::string codec;
  int width = 0, height = 0;
  std::vector<std::vector<std::uint8_t>> frames;  // RGBA
};

// Every frame of the file's video stream, converted to RGBA.
Decoded decode(const fs::path& file) {
  Decoded out;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, file.c_str(), nullptr, nullptr) < 0) return out;
  avformat_find_stream_info(format, nullptr);
  const AVCodec* decoder = nullptr;
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (index < 0 || !decoder) {
    avformat_close_input(&format);
    return out;
  }
  AVCodecContext* codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(codec, format->streams[index]->codecpar);
  avcodec_open2(codec, decoder, nullptr);
  out.codec = avcodec_get_name(codec->codec_id);
  out.width = codec->width;
  out.height = codec->height;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* to_rgba = nullptr;
  auto drain = [&] {
    while (avcodec_receive_frame(codec, frame) == 0) {
      to_rgba = sws_getCachedContext(to_rgba, frame->width, frame->height,
                                     AVPixelFormat(frame->format), frame->width, frame->height,
                                     AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
      std::vector<std::uint8_t> rgba(std::size_t(frame->width) * frame->height * 4);
      std::uint8_t* dst[1] = {rgba.data()};
      const int stride[1] = {frame->width * 4};
      sws_scale(to_rgba, frame->data, frame->linesize, 0, frame->height, dst, stride);
      out.frames.push_back(std::move(rgba));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      avcodec_send_packet(codec, packet);
      drain();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(codec, nullptr);
  drain();
  sws_freeContext(to_rgba);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
  return out;
}

int channel_error(const std::vector<std::uint8_t>& rgba, std::uint32_t width, std::uint32_t x,
                  std::uint32_t y, const std::uint8_t expected[3]) {
  int worst = 0;
  for (int c = 0; c < 3; ++c) {
    worst =
        std::max(worst, std::abs(int(rgba[(std::size_t(y) * width + x) * 4 + c]) - expected[c]));
  }
  return worst;
}

fs::path empty_folder(const std::string& name) {
  const fs::path dir = skitter::testing::temp_path(name);
  fs::create_directories(dir);
  return dir;
}

std::size_t entries(const fs::path& dir) {
  return std::size_t(std::distance(fs::directory_iterator(dir), {}));
}

void write_and_check(const char* name, const char* codec, int frames) {
  const fs::path dir = empty_folder(std::string("video_") + name);
  const fs::path file = dir / name;
  constexpr std::uint32_t kWidth = 320, kHeight = 240;
  {
    VideoWriter writer({file, kWidth, kHeight, 30.0});
    for (int k = 0; k < frames; ++k) writer.write_frame(test_frame(kWidth, kHeight, k));
    EXPECT_FALSE(fs::exists(file)) << "written under a temporary name until finish()";
    writer.finish();
    EXPECT_EQ(writer.frames(), frames);
  }
  EXPECT_EQ(entries(dir), 1u) << "the video and no temporary file";
  const Decoded d = decode(file);
  EXPECT_EQ(d.codec, codec);
  EXPECT_EQ(d.width, int(kWidth));
  EXPECT_EQ(d.height, int(kHeight));
  ASSERT_EQ(d.frames.size(), std::size_t(frames));
  // In every frame, the square's centre is where that frame put it: the order is kept.
  for (int k = 0; k < frames; k += 7) {
    const std::uint32_t cx = std::uint32_t(4 * k + kSquareSide / 2), cy = 16 + kSquareSide / 2;
    EXPECT_LE(channel_error(d.frames[std::size_t(k)], kWidth, cx, cy, kSquare), 12)
        << "frame " << k;
    EXPECT_LE(channel_error(d.frames[std::size_t(k)], kWidth, 300, 200, kBackground), 12)
        << "frame " << k;
  }
  fs::remove_all(dir);
}

TEST(VideoWriter, Mp4IsH264WithEveryFrameInOrder) {
  ASSERT_FALSE(encoder_for(Codec::kH264).empty()) << "this FFmpeg has no H.264 encoder";
  write_and_check("out.mp4", "h264", 60);
}

TEST(VideoWriter, WebmIsVp9WithEveryFrameInOrder) {
  ASSERT_FALSE(encoder_for(Codec::kVp9).empty()) << "this FFmpeg has no VP9 encoder";
  write_and_check("out.webm", "vp9", 15);
}

TEST(VideoWriter, CodecFollowsTheExtension) {
  EXPECT_EQ(codec_for("a/b.mp4"), Codec::kH264);
  EXPECT_EQ(codec_for("B.MP4"), Codec::kH264);
  EXPECT_EQ(codec_for("c.webm"), Codec::kVp9);
  EXPECT_EQ(codec_for("d.avi"), std::nullopt);
  EXPECT_EQ(codec_for("mp4"), std::nullopt);
}

std::string error_of(const VideoDesc& desc) {
  try {
    VideoWriter writer(desc);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

TEST(VideoWriter, UnusableDescriptionsAreNamedAndLeaveNothing) {
  const fs::path dir = empty_folder("video_bad");
  EXPECT_EQ(error_of({dir / "x.avi", 64, 64, 30.0}),
            (dir / "x.avi").string() + ": a video is a .mp4 (H.264) or .webm (VP9) file");
  EXPECT_NE(error_of({dir / "x.mp4", 63, 64, 30.0}).find("must be even"), std::string::npos);
  EXPECT_NE(error_of({dir / "x.mp4", 0, 64, 30.0}).find("must be even"), std::string::npos);
  EXPECT_NE(error_of({dir / "x.mp4", 64, 64, 0.0}).find("fps"), std::string::npos);
  EXPECT_EQ(error_of({"/nonexistent-dir/x.mp4", 64, 64, 30.0}),
            "cannot write /nonexistent-dir/x.mp4: No such file or directory");
  EXPECT_EQ(entries(dir), 0u);
  VideoWriter writer({dir / "x.mp4", 64, 64, 30.0});
  EXPECT_THROW(writer.write_frame(std::vector<std::uint8_t>(10)), video::Error);
  fs::remove_all(dir);
}

TEST(VideoWriter, AnUnfinishedVideoLeavesNoFile) {
  const fs::path dir = empty_folder("video_unfinished");
  {
    VideoWriter writer({dir / "x.mp4", 64, 64, 30.0});
    for (int k = 0; k < 5; ++k) writer.write_frame(test_frame(64, 64, k));
  }
  EXPECT_EQ(entries(dir), 0u);
  fs::remove_all(dir);
}

TEST(VideoWriter, AWriteFailurePartWayIsAWriteErrorAndLeavesNoFile) {
  const fs::path dir = empty_folder("video_limit");
  const fs::path file = dir / "x.mp4";
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 20000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  std::string message;
  try {
    VideoWriter writer({file, 320, 240, 30.0});
    // Noise does not compress: the file passes the limit within a few frames.
    std::vector<std::uint8_t> noise(320 * 240 * 4);
    std::uint32_t state = 1;
    for (int k = 0; k < 30; ++k) {
      for (std::uint8_t& b : noise)
        b = std::uint8_t((state = state * 1664525u + 1013904223u) >> 24);
      writer.write_frame(noise);
    }
    writer.finish();
  } catch (const core::WriteError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(message, "cannot write " + file.string() + ": File too large");
  EXPECT_EQ(entries(dir), 0u) << "no video and no temporary file";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skitter::video
