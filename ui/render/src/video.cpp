#include "lgp/render/video.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"

namespace lgp::render {
namespace {

std::string averror(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

struct VideoWriter::Impl {
  std::string path, temp, codecName;
  int width = 0, height = 0;  // of the input frames
  int encodedWidth = 0, encodedHeight = 0;
  int frames = 0;
  bool finished = false;
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scale = nullptr;

  // Every failure is the output's (a full disk, an unwritable directory, bad options): an
  // InputError naming the file, exit code 2 in the tools.
  [[noreturn]] void fail(const std::string& what, int code = 0) const {
    throw InputError(path, 0, 0, "output",
                     "video: " + what + (code != 0 ? ": " + averror(code) : std::string()));
  }

  // Sends `f` (null: flush) and writes every packet the encoder returns.
  void encode(AVFrame* f) {
    int rc = avcodec_send_frame(encoder, f);
    if (rc < 0) fail("encoding a frame failed", rc);
    for (;;) {
      rc = avcodec_receive_packet(encoder, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) fail("encoding a frame failed", rc);
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(format, packet);
      if (rc < 0) fail("writing " + temp + " failed", rc);
    }
  }

  ~Impl() {
    sws_freeContext(scale);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&encoder);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!finished && !temp.empty()) std::remove(temp.c_str());
  }
  std::unique_ptr<TempFileGuard> guard;
};

VideoWriter::VideoWriter(const std::string& path, int width, int height,
                         const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  v.path = path;
  // libx264 prints its settings at info level on every open: only errors reach stderr (they are
  // also in the exception's message).
  av_log_set_level(AV_LOG_ERROR);
  if (width < 2 || height < 2)
    v.fail("frames of " + std::to_string(width) + "x" + std::to_string(height) +
           " pixels are too small (at least 2x2)");
  if (options.fps < 1 || options.fps > 240)
    v.fail("fps must be in 1..240, got " + std::to_string(options.fps));
  if (options.quality < 0 || options.quality > 51)
    v.fail("quality must be in 0..51, got " + std::to_string(options.quality));
  v.width = width;
  v.height = height;
  v.encodedWidth = width & ~1;
  v.encodedHeight = height & ~1;

  const AVCodec* codec = nullptr;
  if (options.codec.empty()) {
    codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  } else if (options.codec == "libx264" || options.codec == "mpeg4") {
    codec = avcodec_find_encoder_by_name(options.codec.c_str());
  } else {
    v.fail("unknown codec '" + options.codec + "' (libx264 or mpeg4)");
  }
  if (!codec)
    v.fail("this libavcodec has no " +
           (options.codec.empty() ? std::string("H.264 or MPEG-4") : options.codec) + " encoder");
  v.codecName = codec->name;

  v.temp = path + ".tmp";
  v.guard = std::make_unique<TempFileGuard>(v.temp);  // removed should a signal end the process
  int rc = avformat_alloc_output_context2(&v.format, nullptr, "mp4", v.temp.c_str());
  if (rc < 0 || !v.format) v.fail("cannot create an MP4 muxer", rc);
  v.format->flags |= AVFMT_FLAG_BITEXACT;  // no library version or clock in the header
  v.stream = avformat_new_stream(v.format, nullptr);
  if (!v.stream) v.fail("cannot create a video stream");
  v.encoder = avcodec_alloc_context3(codec);
  if (!v.encoder) v.fail("cannot allocate the encoder");
  AVCodecContext* e = v.encoder;
  e->width = v.encodedWidth;
  e->height = v.encodedHeight;
  e->pix_fmt = AV_PIX_FMT_YUV420P;  // what every player decodes
  e->time_base = AVRational{1, options.fps};
  e->framerate = AVRational{options.fps, 1};
  e->gop_size = options.fps;  // a keyframe every second: seeking works in players
  e->max_b_frames = 0;        // packets in frame order, one per frame
  e->thread_count = 1;        // one thread: the same bytes on every run
  e->flags |= AV_CODEC_FLAG_BITEXACT;
  if (v.format->oformat->flags & AVFMT_GLOBALHEADER) e->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* codecOptions = nullptr;
  if (v.codecName == "libx264") {
    av_dict_set(&codecOptions, "crf", std::to_string(options.quality).c_str(), 0);
    av_dict_set(&codecOptions, "preset", "medium", 0);
    av_dict_set(&codecOptions, "tune", "animation", 0);  // flat shaded renders
  } else {
    e->flags |= AV_CODEC_FLAG_QSCALE;
    e->global_quality = FF_QP2LAMBDA * std::max(2, std::min(31, options.quality / 2 + 1));
  }
  rc = avcodec_open2(e, codec, &codecOptions);
  av_dict_free(&codecOptions);
  if (rc < 0) v.fail("cannot open the " + v.codecName + " encoder", rc);
  rc = avcodec_parameters_from_context(v.stream->codecpar, e);
  if (rc < 0) v.fail("cannot set the stream parameters", rc);
  v.stream->time_base = e->time_base;
  v.stream->avg_frame_rate = e->framerate;

  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  if (!v.frame || !v.packet) v.fail("out of memory");
  v.frame->format = e->pix_fmt;
  v.frame->width = e->width;
  v.frame->height = e->height;
  rc = av_frame_get_buffer(v.frame, 0);
  if (rc < 0) v.fail("cannot allocate a frame", rc);
  v.scale = sws_getContext(
      v.encodedWidth, v.encodedHeight, AV_PIX_FMT_RGBA, v.encodedWidth, v.encodedHeight,
      AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_BITEXACT | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
  if (!v.scale) v.fail("cannot create the RGBA to YUV converter");

  rc = avio_open(&v.format->pb, v.temp.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) v.fail("cannot open " + v.temp + " for writing", rc);
  rc = avformat_write_header(v.format, nullptr);
  if (rc < 0) v.fail("cannot write the MP4 header", rc);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::add(const Image& img) {
  Impl& v = *impl_;
  if (v.finished) v.fail("add after finish");
  if (img.width != v.width || img.height != v.height ||
      img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4)
    v.fail("frame " + std::to_string(v.frames) + " is " + std::to_string(img.width) + "x" +
           std::to_string(img.height) + ", the video " + std::to_string(v.width) + "x" +
           std::to_string(v.height));
  int rc = av_frame_make_writable(v.frame);
  if (rc < 0) v.fail("cannot write into the frame", rc);
  const std::uint8_t* src[1] = {img.rgba.data()};
  const int stride[1] = {img.width * 4};
  sws_scale(v.scale, src, stride, 0, v.encodedHeight, v.frame->data, v.frame->linesize);
  v.frame->pts = v.frames;
  v.encode(v.frame);
  ++v.frames;
}

void VideoWriter::finish() {
  Impl& v = *impl_;
  if (v.finished) return;
  if (v.frames == 0) v.fail("no frames were added");
  v.encode(nullptr);
  int rc = av_write_trailer(v.format);
  if (rc < 0) v.fail("cannot write the MP4 trailer", rc);
  rc = avio_closep(&v.format->pb);
  if (rc < 0) v.fail("cannot close " + v.temp, rc);
  std::error_code ec;
  std::filesystem::rename(v.temp, v.path, ec);
  if (ec) v.fail("rename of " + v.temp + " failed: " + ec.message());
  v.finished = true;
  v.guard.reset();
}

int VideoWriter::frames() const { return impl_->frames; }
const std::string& VideoWriter::codec() const { return impl_->codecName; }

VideoInfo probeVideo(const std::string& path) {
  av_log_set_level(AV_LOG_ERROR);
  AVFormatContext* format = nullptr;
  int rc = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
  if (rc < 0) throw std::runtime_error("video " + path + ": cannot open: " + averror(rc));
  struct Close {
    AVFormatContext** f;
    ~Close() { avformat_close_input(f); }
  } close{&format};
  rc = avformat_find_stream_info(format, nullptr);
  if (rc < 0) throw std::runtime_error("video " + path + ": no stream info: " + averror(rc));
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) throw std::runtime_error("video " + path + ": no video stream");
  const AVStream* s = format->streams[index];
  VideoInfo info;
  info.width = s->codecpar->width;
  info.height = s->codecpar->height;
  info.fps = s->avg_frame_rate.den ? av_q2d(s->avg_frame_rate) : 0.0;
  info.codec = avcodec_get_name(s->codecpar->codec_id);
  AVPacket* p = av_packet_alloc();
  while (av_read_frame(format, p) >= 0) {
    if (p->stream_index == index) ++info.frames;
    av_packet_unref(p);
  }
  av_packet_free(&p);
  return info;
}

}  // namespace lgp::render
