// ProbeVideo: demuxes and decodes a video file with libavformat/libavcodec and reports what a
// player sees — codec, frame size, number of decodable frames, frame rate. Used to check written
// videos (tests, scenario checks) independently of the encoder's own bookkeeping. Decodes every
// frame, so it costs about as much as playing the file.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "nav/common/result.hpp"

namespace bipednav::sim::render {

struct VideoInfo {
  std::string codec;  // decoder name ("h264", "mpeg4")
  int width = 0;      // px, of the decoded frames
  int height = 0;     // px
  int frames = 0;     // frames decoded
  double fps = 0.0;   // stream's average frame rate (frames/s), 0 if unknown
  std::vector<std::array<int, 3>> center_rgb;  // centre pixel (RGB) per frame, if asked for
};

/// Errors when the file cannot be opened or has no decodable video stream.
Result<VideoInfo> ProbeVideo(const std::string& path, bool sample_center_pixels = false);

}  // namespace bipednav::sim::render
