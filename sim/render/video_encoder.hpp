// VideoEncoder: RGB frames → H.264 MP4 through FFmpeg's libraries (libavcodec/libavformat/
// libswscale), in process: no temporary files, no external programs.
//
// Codec: libx264 (avcodec_find_encoder(AV_CODEC_ID_H264)) at `preset`/`crf`; if no H.264 encoder
// exists or it fails to open, MPEG-4 part 2 (AV_CODEC_ID_MPEG4) at `mpeg4_bit_rate` is used
// instead and fell_back()/note() say so. Pixels are converted with swscale from packed RGB24
// (top-down, see rgb_image.hpp) to YUV420P (BT.601, limited range); frames of another size are
// scaled to the configured size.
//
// Crash safety: the MP4 is FRAGMENTED (movflags frag_keyframe+empty_moov+default_base_moof) and
// every packet is flushed to the file (AVFMT_FLAG_FLUSH_PACKETS), with no B-frames, so the file on
// disk is playable at every keyframe: a process that dies without Close() loses at most the last
// keyframe_interval frames. Close() (also run by the destructor) drains the encoder and writes the
// trailer, so an encoder that is merely destroyed — e.g. when a run fails by an early return or an
// exception — leaves a complete file.
//
// Timing: frame k is stamped k / fps seconds. Progress reporting is the caller's business
// (frames_written()).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "nav/common/result.hpp"
#include "sim/render/rgb_image.hpp"

namespace bipednav::sim::render {

struct VideoEncoderConfig {
  std::string path;                       // output file (.mp4), required
  int width = 1280;                       // px, even, > 0 (YUV420P)
  int height = 720;                       // px, even, > 0
  int fps = 30;                           // frames per second of video, > 0
  std::string codec = "h264";             // "h264" (libx264, MPEG-4 fallback) or "mpeg4"
  std::string preset = "veryfast";        // x264 preset (ultrafast … veryslow)
  int crf = 23;                           // x264 constant rate factor, 0…51 (lower = better)
  bool low_latency = true;                // x264 tune=zerolatency: no lookahead, packets at once
  int keyframe_interval = 0;              // frames per keyframe = per MP4 fragment; 0 → fps (1 s)
  std::int64_t mpeg4_bit_rate = 8000000;  // bit/s, MPEG-4 part 2 only
  int threads = 0;                        // encoder threads, 0 = libavcodec's choice
};

class VideoEncoder {
 public:
  static Result<std::unique_ptr<VideoEncoder>> Create(const VideoEncoderConfig& config);
  ~VideoEncoder();  // Close(), errors ignored
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Encodes one frame (packed RGB24, top row first, `width * 3` bytes per row).
  Result<bool> PushFrame(const std::uint8_t* rgb, int width, int height);
  Result<bool> PushFrame(const RgbImage& image) {
    return PushFrame(image.data.data(), image.width, image.height);
  }

  /// Drains the encoder, writes the trailer and closes the file. Idempotent; after it,
  /// PushFrame() fails.
  Result<bool> Close();

  bool closed() const;
  /// Frames accepted by PushFrame() so far.
  std::int64_t frames_written() const;
  /// libavcodec encoder name actually used ("libx264", "mpeg4").
  std::string codec_name() const;
  /// True when H.264 was asked for but MPEG-4 part 2 is used; note() says why.
  bool fell_back() const;
  const std::string& note() const;

 private:
  struct Impl;
  explicit VideoEncoder(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bipednav::sim::render
