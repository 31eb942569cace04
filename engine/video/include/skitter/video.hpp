#pragma once
/// @file
/// Everything in skitter::video: RGBA8 frames (e.g. what render::OffscreenTarget reads back) to
/// an H.264 .mp4 or VP9 .webm through FFmpeg's libraries. Link `skitter::video`; it needs
/// FFmpeg's libavformat, libavcodec, libswscale and libavutil, not the renderer.

#include "skitter/video/error.hpp"
#include "skitter/video/video_writer.hpp"

/// Video files from rendered frames.
namespace skitter::video {}
