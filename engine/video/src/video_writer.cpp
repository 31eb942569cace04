#include "skitter/video/video_writer.hpp"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "skitter/core/atomic_file.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace skitter::video {

namespace {

std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

const char* codec_name(Codec codec) {
  return codec == Codec::kH264 ? "H.264" : "VP9";
}

// The encoder write uses: the libraries Debian's libavcodec59 is built with first, then whatever
// else encodes the codec.
const AVCodec* find_encoder(Codec codec) {
  const AVCodec* found =
      avcodec_find_encoder_by_name(codec == Codec::kH264 ? "libx264" : "libvpx-vp9");
  if (!found)
    found = avcodec_find_encoder(codec == Codec::kH264 ? AV_CODEC_ID_H264 : AV_CODEC_ID_VP9);
  return found;
}

// A name beside the target that no other writer picks (as core::AtomicFile's).
std::filesystem::path temporary_name(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name.append(target.filename().string()).append(".tmp.").append(std::to_string(::getpid()));
  name.append(".").append(std::to_string(counter++));
  return target.parent_path() / name;
}

}  // namespace

std::optional<Codec> codec_for(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".mp4") return Codec::kH264;
  if (extension == ".webm") return Codec::kVp9;
  return std::nullopt;
}

void silence_ffmpeg_log() {
  av_log_set_level(AV_LOG_QUIET);
}

std::string encoder_for(Codec codec) {
  const AVCodec* encoder = find_encoder(codec);
  return encoder ? encoder->name : "";
}

struct VideoWriter::Impl {
  std::filesystem::path file;
  std::filesystem::path temporary;  // empty until created, and after the rename
  std::string encoder_name;
  std::uint32_t width = 0, height = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int frames = 0;
  bool broken = false;  // a call threw: the file is unusable

  ~Impl() { release(); }

  void release() {
    if (format && format->pb) avio_closep(&format->pb);
    avformat_free_context(format);
    format = nullptr;
    avcodec_free_context(&codec);
    sws_freeContext(scaler);
    scaler = nullptr;
    av_frame_free(&frame);
    av_packet_free(&packet);
    if (!temporary.empty()) {
      ::unlink(temporary.c_str());
      temporary.clear();
    }
  }

  [[noreturn]] void fail_encoder(const std::string& what, int code) {
    broken = true;
    release();
    throw Error(file.string() + ": " + what + ": " + av_message(code));
  }
  [[noreturn]] void fail_write(int code) {
    broken = true;
    release();
    throw core::WriteError("cannot write " + file.string() + ": " + av_message(code));
  }

  // Sends a frame (nullptr: drain) and writes every packet the encoder has ready.
  void encode(const AVFrame* input) {
    int result = avcodec_send_frame(codec, input);
    if (result < 0) fail_encoder("the " + encoder_name + " encoder failed", result);
    for (;;) {
      result = avcodec_receive_packet(codec, packet);
      if (result == AVERROR(EAGAIN) || result == AVERROR_EOF) return;
      if (result < 0) fail_encoder("the " + encoder_name + " encoder failed", result);
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      result = av_interleaved_write_frame(format, packet);  // takes the packet's data
      if (result < 0) fail_write(result);
    }
  }
};

VideoWriter::VideoWriter(const VideoDesc& desc) : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  v.file = desc.file;
  v.width = desc.width;
  v.height = desc.height;
  const std::string name = desc.file.string();
  const std::optional<Codec> codec = codec_for(desc.file);
  if (!codec) {
    throw Error(name + ": a video is a .mp4 (H.264) or .webm (VP9) file");
  }
  if (desc.width == 0 || desc.height == 0 || desc.width % 2 != 0 || desc.height % 2 != 0 ||
      desc.width > 8192 || desc.height > 8192) {
    throw Error(name + ": the video size must be even and at most 8192 (4:2:0 chroma), not " +
                std::to_string(desc.width) + "x" + std::to_string(desc.height));
  }
  if (!(desc.fps > 0.0 && desc.fps <= 1000.0)) throw Error(name + ": fps must be in (0, 1000]");
  const AVCodec* encoder = find_encoder(*codec);
  if (!encoder) {
    const Codec other = *codec == Codec::kH264 ? Codec::kVp9 : Codec::kH264;
    std::string message =
        name + ": this FFmpeg (libavcodec) has no " + codec_name(*codec) + " encoder";
    message += find_encoder(other)
                   ? std::string(" (it has ") + codec_name(other) + ": use ." +
                         (other == Codec::kH264 ? "mp4" : "webm") + ")"
                   : " and no " + std::string(codec_name(other)) + " encoder either";
    throw Error(message);
  }
  v.encoder_name = encoder->name;

  int result = avformat_alloc_output_context2(&v.format, nullptr, nullptr, name.c_str());
  if (result < 0 || !v.format) v.fail_encoder("no container for this file name", result);
  v.codec = avcodec_alloc_context3(encoder);
  if (!v.codec) v.fail_encoder("cannot make the encoder", AVERROR(ENOMEM));
  v.codec->width = int(desc.width);
  v.codec->height = int(desc.height);
  v.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  v.codec->framerate = av_d2q(desc.fps, 100000);
  v.codec->time_base = av_inv_q(v.codec->framerate);
  // What libswscale's RGB to YUV conversion produces, so players convert back the same way.
  v.codec->colorspace = AVCOL_SPC_SMPTE170M;
  v.codec->color_range = AVCOL_RANGE_MPEG;
  if (v.format->oformat->flags & AVFMT_GLOBALHEADER) v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  // Fast settings: a headless run should spend its time rendering, not encoding.
  if (v.encoder_name == "libx264") {
    av_dict_set(&options, "preset", "veryfast", 0);
    av_dict_set(&options, "crf", "20", 0);
  } else if (v.encoder_name == "libvpx-vp9") {
    av_dict_set(&options, "deadline", "realtime", 0);
    av_dict_set(&options, "cpu-used", "8", 0);
    av_dict_set(&options, "row-mt", "1", 0);
    av_dict_set(&options, "crf", "32", 0);
    v.codec->bit_rate = 0;  // constant quality
  }
  result = avcodec_open2(v.codec, encoder, &options);
  av_dict_free(&options);
  if (result < 0) v.fail_encoder("cannot open the " + v.encoder_name + " encoder", result);

  v.stream = avformat_new_stream(v.format, nullptr);
  if (!v.stream) v.fail_encoder("cannot add a stream", AVERROR(ENOMEM));
  v.stream->time_base = v.codec->time_base;
  result = avcodec_parameters_from_context(v.stream->codecpar, v.codec);
  if (result < 0) v.fail_encoder("cannot set the stream's parameters", result);

  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  if (!v.frame || !v.packet) v.fail_encoder("cannot allocate frames", AVERROR(ENOMEM));
  v.frame->format = v.codec->pix_fmt;
  v.frame->width = v.codec->width;
  v.frame->height = v.codec->height;
  result = av_frame_get_buffer(v.frame, 0);
  if (result < 0) v.fail_encoder("cannot allocate frames", result);
  v.scaler =
      sws_getContext(v.codec->width, v.codec->height, AV_PIX_FMT_RGBA, v.codec->width,
                     v.codec->height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!v.scaler) v.fail_encoder("cannot convert RGBA to YUV", AVERROR(EINVAL));

  // The mp4 muxer seeks back to finish its index, so FFmpeg writes the file itself (not through
  // core::AtomicFile's stream); "file:" keeps a ':' in the name from reading as a protocol.
  const std::filesystem::path temporary = temporary_name(desc.file);
  result = avio_open(&v.format->pb, ("file:" + temporary.string()).c_str(), AVIO_FLAG_WRITE);
  if (result < 0) v.fail_write(result);
  v.temporary = temporary;
  result = avformat_write_header(v.format, nullptr);
  if (result < 0) v.fail_write(result);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write_frame(std::span<const std::uint8_t> rgba) {
  Impl& v = *impl_;
  if (v.broken || !v.format) throw Error(v.file.string() + ": the video is closed or failed");
  if (rgba.size() != std::size_t(v.width) * v.height * 4) {
    throw Error(v.file.string() + ": a frame of " + std::to_string(rgba.size()) + " bytes for a " +
                std::to_string(v.width) + "x" + std::to_string(v.height) + " RGBA video");
  }
  int result = av_frame_make_writable(v.frame);
  if (result < 0) v.fail_encoder("cannot reuse the frame", result);
  const std::uint8_t* source[1] = {rgba.data()};
  const int stride[1] = {int(v.width * 4)};
  sws_scale(v.scaler, source, stride, 0, int(v.height), v.frame->data, v.frame->linesize);
  v.frame->pts = v.frames;
  v.encode(v.frame);
  ++v.frames;
}

void VideoWriter::finish() {
  Impl& v = *impl_;
  if (v.broken || !v.format) throw Error(v.file.string() + ": the video is closed or failed");
  v.encode(nullptr);
  int result = av_write_trailer(v.format);
  if (result < 0) v.fail_write(result);
  if (v.format->pb->error < 0) v.fail_write(v.format->pb->error);
  result = avio_closep(&v.format->pb);
  if (result < 0) v.fail_write(result);
  if (::rename(v.temporary.c_str(), v.file.c_str()) != 0) v.fail_write(AVERROR(errno));
  v.temporary.clear();
  v.release();
}

int VideoWriter::frames() const {
  return impl_->frames;
}

const std::string& VideoWriter::encoder() const {
  return impl_->encoder_name;
}

}  // namespace skitter::video
