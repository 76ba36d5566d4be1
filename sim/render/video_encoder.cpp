#include "sim/render/video_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <utility>

namespace bipednav::sim::render {
namespace {

std::string AvError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof(buf));
  return buf;
}

Error Fail(const std::string& what, int code) {
  return MakeError("VideoEncoder: " + what + ": " + AvError(code));
}

}  // namespace

struct VideoEncoder::Impl {
  VideoEncoderConfig config;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::int64_t frames = 0;
  bool header_written = false;
  bool closed = false;
  bool fell_back = false;
  std::string note;
  std::string codec_name;

  ~Impl() { Free(); }

  void Free() {
    if (sws != nullptr) sws_freeContext(sws);
    sws = nullptr;
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
      format = nullptr;
    }
  }

  // Opens `c` as the encoder; returns the libav error code (0 on success).
  int OpenCodec(const AVCodec* c) {
    avcodec_free_context(&codec);
    codec = avcodec_alloc_context3(c);
    if (codec == nullptr) return AVERROR(ENOMEM);
    codec->width = config.width;
    codec->height = config.height;
    codec->time_base = AVRational{1, config.fps};
    codec->framerate = AVRational{config.fps, 1};
    codec->pix_fmt = AV_PIX_FMT_YUV420P;
    codec->gop_size = config.keyframe_interval > 0 ? config.keyframe_interval : config.fps;
    codec->max_b_frames = 0;
    codec->thread_count = config.threads;
    codec->color_range = AVCOL_RANGE_MPEG;
    codec->colorspace = AVCOL_SPC_SMPTE170M;
    if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (c->id == AV_CODEC_ID_H264) {
      av_opt_set(codec->priv_data, "preset", config.preset.c_str(), 0);
      av_opt_set_int(codec->priv_data, "crf", config.crf, 0);
      if (config.low_latency) av_opt_set(codec->priv_data, "tune", "zerolatency", 0);
    } else {
      codec->bit_rate = config.mpeg4_bit_rate;
    }
    codec_name = c->name;
    return avcodec_open2(codec, c, nullptr);
  }

  // Sends `f` (nullptr = flush) and writes every packet the encoder returns.
  Result<bool> Encode(AVFrame* f) {
    int rc = avcodec_send_frame(codec, f);
    if (rc < 0) return Fail("avcodec_send_frame", rc);
    while (true) {
      rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return true;
      if (rc < 0) return Fail("avcodec_receive_packet", rc);
      if (packet->duration == 0) packet->duration = 1;  // one frame, in codec time base
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_write_frame(format, packet);  // one stream: no interleaving queue needed
      av_packet_unref(packet);
      if (rc < 0) return Fail("av_write_frame", rc);
    }
  }
};

VideoEncoder::VideoEncoder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

VideoEncoder::~VideoEncoder() { Close(); }

Result<std::unique_ptr<VideoEncoder>> VideoEncoder::Create(const VideoEncoderConfig& config) {
  if (config.path.empty()) return MakeError("VideoEncoder: path is empty");
  if (config.width <= 0 || config.height <= 0 || config.width % 2 != 0 || config.height % 2 != 0) {
    return MakeError("VideoEncoder: width and height must be positive and even, got " +
                     std::to_string(config.width) + "x" + std::to_string(config.height));
  }
  if (config.fps <= 0) return MakeError("VideoEncoder: fps must be > 0");
  if (config.codec != "h264" && config.codec != "mpeg4") {
    return MakeError("VideoEncoder: codec must be \"h264\" or \"mpeg4\", got \"" + config.codec +
                     "\"");
  }
  if (config.crf < 0 || config.crf > 51) return MakeError("VideoEncoder: crf must be in 0..51");
  if (config.keyframe_interval < 0 || config.threads < 0 || config.mpeg4_bit_rate <= 0) {
    return MakeError("VideoEncoder: keyframe_interval, threads must be >= 0, bit rate > 0");
  }

  // libav logs every encoder's settings at INFO level; keep stderr for warnings and errors.
  if (av_log_get_level() > AV_LOG_WARNING) av_log_set_level(AV_LOG_WARNING);
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  int rc = avformat_alloc_output_context2(&impl->format, nullptr, "mp4", config.path.c_str());
  if (rc < 0 || impl->format == nullptr) return Fail("cannot set up MP4 output", rc);

  bool opened = false;
  if (config.codec == "h264") {
    if (const AVCodec* h264 = avcodec_find_encoder(AV_CODEC_ID_H264)) {
      rc = impl->OpenCodec(h264);
      opened = rc >= 0;
      if (!opened) impl->note = "H.264 encoder failed to open (" + AvError(rc) + "); ";
    } else {
      impl->note = "no H.264 encoder in this libavcodec; ";
    }
    if (!opened) {
      impl->fell_back = true;
      impl->note += "using MPEG-4 part 2 instead";
    }
  }
  if (!opened) {
    const AVCodec* mpeg4 = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    if (mpeg4 == nullptr) return MakeError("VideoEncoder: neither H.264 nor MPEG-4 encoder found");
    rc = impl->OpenCodec(mpeg4);
    if (rc < 0) return Fail("cannot open the MPEG-4 encoder", rc);
  }

  impl->stream = avformat_new_stream(impl->format, nullptr);
  if (impl->stream == nullptr) return MakeError("VideoEncoder: avformat_new_stream failed");
  impl->stream->time_base = impl->codec->time_base;
  rc = avcodec_parameters_from_context(impl->stream->codecpar, impl->codec);
  if (rc < 0) return Fail("avcodec_parameters_from_context", rc);

  rc = avio_open(&impl->format->pb, config.path.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) return Fail("cannot open " + config.path + " for writing", rc);
  impl->format->flags |= AVFMT_FLAG_FLUSH_PACKETS;
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
  rc = avformat_write_header(impl->format, &options);
  av_dict_free(&options);
  if (rc < 0) return Fail("avformat_write_header", rc);
  impl->header_written = true;
  avio_flush(impl->format->pb);

  impl->frame = av_frame_alloc();
  impl->packet = av_packet_alloc();
  if (impl->frame == nullptr || impl->packet == nullptr) {
    return MakeError("VideoEncoder: out of memory");
  }
  impl->frame->format = AV_PIX_FMT_YUV420P;
  impl->frame->width = config.width;
  impl->frame->height = config.height;
  rc = av_frame_get_buffer(impl->frame, 0);
  if (rc < 0) return Fail("av_frame_get_buffer", rc);
  return Result<std::unique_ptr<VideoEncoder>>(
      std::unique_ptr<VideoEncoder>(new VideoEncoder(std::move(impl))));
}

Result<bool> VideoEncoder::PushFrame(const std::uint8_t* rgb, int width, int height) {
  Impl& s = *impl_;
  if (s.closed) return MakeError("VideoEncoder: PushFrame after Close");
  if (rgb == nullptr || width <= 0 || height <= 0) {
    return MakeError("VideoEncoder: empty frame");
  }
  s.sws =
      sws_getCachedContext(s.sws, width, height, AV_PIX_FMT_RGB24, s.config.width, s.config.height,
                           AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (s.sws == nullptr) return MakeError("VideoEncoder: swscale cannot convert this frame");
  const int rc = av_frame_make_writable(s.frame);
  if (rc < 0) return Fail("av_frame_make_writable", rc);
  const std::uint8_t* src[1] = {rgb};
  const int src_stride[1] = {3 * width};
  sws_scale(s.sws, src, src_stride, 0, height, s.frame->data, s.frame->linesize);
  s.frame->pts = s.frames;
  Result<bool> sent = s.Encode(s.frame);
  if (!sent.ok()) return sent;
  ++s.frames;
  return true;
}

Result<bool> VideoEncoder::Close() {
  Impl& s = *impl_;
  if (s.closed) return true;
  s.closed = true;
  Result<bool> drained = s.Encode(nullptr);
  std::string error = drained.ok() ? "" : drained.error();
  if (s.header_written) {
    const int rc = av_write_trailer(s.format);
    if (rc < 0 && error.empty()) error = Fail("av_write_trailer", rc).message;
  }
  s.Free();
  if (!error.empty()) return MakeError(error);
  return true;
}

bool VideoEncoder::closed() const { return impl_->closed; }
std::int64_t VideoEncoder::frames_written() const { return impl_->frames; }
std::string VideoEncoder::codec_name() const { return impl_->codec_name; }
bool VideoEncoder::fell_back() const { return impl_->fell_back; }
const std::string& VideoEncoder::note() const { return impl_->note; }

}  // namespace bipednav::sim::render
