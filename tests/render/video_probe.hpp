// Independent check of written videos: demux and decode a file with libavformat/libavcodec and
// report what a player would see.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace bipednav::sim::render::testing {

struct VideoProbe {
  bool opened = false;
  std::string error;
  std::string codec;  // decoder name
  int width = 0;
  int height = 0;
  int frames = 0;                              // frames decoded
  std::vector<std::array<int, 3>> center_rgb;  // centre pixel of every decoded frame (RGB)
};

VideoProbe ProbeVideo(const std::string& path);

}  // namespace bipednav::sim::render::testing
