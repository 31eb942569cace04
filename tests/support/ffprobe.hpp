#pragma once
// A video file as ffprobe (FFmpeg's command-line tool, not the library code that wrote it) reads
// it: the first video stream's codec and size, and its frame count from decoding every frame.
// SKITTER_FFPROBE is the ffprobe program found at configure time (Debian package ffmpeg). Tests
// that read a video back skip, saying why, where it is missing:
//   if (const std::string why = skitter::testing::ffprobe_missing(); !why.empty()) GTEST_SKIP() <<
//   why;

#include <unistd.h>

#include <sstream>
#include <string>

#include "process_runner.hpp"

namespace skitter::testing {

struct ProbedVideo {
  std::string codec;
  int width = 0, height = 0, frames = 0;
  std::string error;  // why nothing was read
};

// Why ffprobe cannot be run here, or "" when it can.
inline std::string ffprobe_missing() {
  const std::string program = SKITTER_FFPROBE;
  if (program.empty() || program.find("NOTFOUND") != std::string::npos) {
    return "ffprobe was not found at configure time (install the Debian package ffmpeg and "
           "re-run cmake); skipping the check that reads the video back";
  }
  if (::access(program.c_str(), X_OK) != 0) {
    return "ffprobe (" + program +
           ") is no longer there; skipping the check that reads the "
           "video back";
  }
  return "";
}

inline ProbedVideo ffprobe(const std::string& file) {
  ProbedVideo v;
  const std::string program = SKITTER_FFPROBE;
  if (const std::string why = ffprobe_missing(); !why.empty()) {
    v.error = why;
    return v;
  }
  const ProcessResult r =
      run_command("'" + program +
                  "' -v error -count_frames -select_streams v:0 -show_entries "
                  "stream=codec_name,width,height,nb_read_frames -of default=noprint_wrappers=1 '" +
                  file + "'");
  if (r.exit_code != 0) {
    v.error = "ffprobe failed: " + r.err;
    return v;
  }
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "codec_name") v.codec = value;
    if (key == "width") v.width = std::stoi(value);
    if (key == "height") v.height = std::stoi(value);
    if (key == "nb_read_frames") v.frames = std::stoi(value);
  }
  return v;
}

}  // namespace skitter::testing
