#include "tests/render/video_probe.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace bipednav::sim::render::testing {
namespace {

void CenterPixel(AVFrame* f, VideoProbe* out) {
  // Convert the whole frame to RGB24 and take the centre pixel.
  SwsContext* sws =
      sws_getContext(f->width, f->height, static_cast<AVPixelFormat>(f->format), f->width,
                     f->height, AV_PIX_FMT_RGB24, SWS_POINT, nullptr, nullptr, nullptr);
  if (sws == nullptr) return;
  std::vector<uint8_t> rgb(static_cast<std::size_t>(f->width) * f->height * 3);
  uint8_t* dst[1] = {rgb.data()};
  const int stride[1] = {3 * f->width};
  sws_scale(sws, f->data, f->linesize, 0, f->height, dst, stride);
  sws_freeContext(sws);
  const std::size_t i = (static_cast<std::size_t>(f->height / 2) * f->width + f->width / 2) * 3;
  out->center_rgb.push_back({rgb[i], rgb[i + 1], rgb[i + 2]});
}

}  // namespace

VideoProbe ProbeVideo(const std::string& path) {
  VideoProbe out;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) {
    out.error = "avformat_open_input failed";
    return out;
  }
  if (avformat_find_stream_info(fmt, nullptr) < 0) out.error = "no stream info";
  const AVCodec* dec = nullptr;
  const int index = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &dec, 0);
  if (index < 0 || dec == nullptr) {
    out.error = "no video stream";
    avformat_close_input(&fmt);
    return out;
  }
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, fmt->streams[index]->codecpar);
  if (avcodec_open2(ctx, dec, nullptr) < 0) {
    out.error = "cannot open decoder";
  } else {
    out.opened = true;
    out.codec = dec->name;
    AVPacket* pkt = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    auto drain = [&]() {
      while (avcodec_receive_frame(ctx, frame) == 0) {
        ++out.frames;
        out.width = frame->width;
        out.height = frame->height;
        CenterPixel(frame, &out);
      }
    };
    while (av_read_frame(fmt, pkt) >= 0) {
      if (pkt->stream_index == index && avcodec_send_packet(ctx, pkt) >= 0) drain();
      av_packet_unref(pkt);
    }
    avcodec_send_packet(ctx, nullptr);
    drain();
    av_frame_free(&frame);
    av_packet_free(&pkt);
  }
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return out;
}

}  // namespace bipednav::sim::render::testing
