#include "sim/render/video_probe.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <cstdint>

namespace bipednav::sim::render {
namespace {

void SampleCenter(const AVFrame* f, VideoInfo* out) {
  SwsContext* sws =
      sws_getContext(f->width, f->height, static_cast<AVPixelFormat>(f->format), f->width,
                     f->height, AV_PIX_FMT_RGB24, SWS_POINT, nullptr, nullptr, nullptr);
  if (sws == nullptr) return;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(f->width) * f->height * 3);
  std::uint8_t* dst[1] = {rgb.data()};
  const int stride[1] = {3 * f->width};
  sws_scale(sws, f->data, f->linesize, 0, f->height, dst, stride);
  sws_freeContext(sws);
  const std::size_t i = (static_cast<std::size_t>(f->height / 2) * f->width + f->width / 2) * 3;
  out->center_rgb.push_back({rgb[i], rgb[i + 1], rgb[i + 2]});
}

// Owns the libav objects of one probe.
struct Decoder {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  ~Decoder() {
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }
};

}  // namespace

Result<VideoInfo> ProbeVideo(const std::string& path, bool sample_center_pixels) {
  Decoder d;
  if (avformat_open_input(&d.format, path.c_str(), nullptr, nullptr) < 0) {
    return MakeError("ProbeVideo: cannot open " + path);
  }
  if (avformat_find_stream_info(d.format, nullptr) < 0) {
    return MakeError("ProbeVideo: no stream information in " + path);
  }
  const AVCodec* decoder = nullptr;
  const int index = av_find_best_stream(d.format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (index < 0 || decoder == nullptr) return MakeError("ProbeVideo: no video stream in " + path);
  d.codec = avcodec_alloc_context3(decoder);
  d.packet = av_packet_alloc();
  d.frame = av_frame_alloc();
  if (d.codec == nullptr || d.packet == nullptr || d.frame == nullptr) {
    return MakeError("ProbeVideo: out of memory");
  }
  const AVStream* stream = d.format->streams[index];
  if (avcodec_parameters_to_context(d.codec, stream->codecpar) < 0 ||
      avcodec_open2(d.codec, decoder, nullptr) < 0) {
    return MakeError("ProbeVideo: cannot open the decoder for " + path);
  }
  VideoInfo info;
  info.codec = decoder->name;
  if (stream->avg_frame_rate.den != 0) info.fps = av_q2d(stream->avg_frame_rate);
  auto drain = [&]() {
    while (avcodec_receive_frame(d.codec, d.frame) == 0) {
      ++info.frames;
      info.width = d.frame->width;
      info.height = d.frame->height;
      if (sample_center_pixels) SampleCenter(d.frame, &info);
    }
  };
  while (av_read_frame(d.format, d.packet) >= 0) {
    if (d.packet->stream_index == index && avcodec_send_packet(d.codec, d.packet) >= 0) drain();
    av_packet_unref(d.packet);
  }
  avcodec_send_packet(d.codec, nullptr);
  drain();
  return info;
}

}  // namespace bipednav::sim::render
