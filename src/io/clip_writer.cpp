#include "io/clip_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <stb_image_write.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace paperfold::io {

namespace fs = std::filesystem;

bool clip_format_of(const std::string& path, ClipFormat& format, std::string& error) {
  const fs::path p(path);
  const std::string ext = p.extension().string();
  if (!path.empty() && (path.back() == '/' || ext.empty())) {
    format = ClipFormat::PngFolder;
    return true;
  }
  if (ext == ".gif") format = ClipFormat::Gif;
  else if (ext == ".mp4") format = ClipFormat::Mp4;
  else {
    error = "a clip is a .gif, an .mp4 or a folder of PNGs (a path ending in '/'), not '" + path + "'";
    return false;
  }
  return true;
}

const char* to_string(ClipFormat f) {
  switch (f) {
    case ClipFormat::Gif: return "gif";
    case ClipFormat::Mp4: return "mp4";
    case ClipFormat::PngFolder: return "png folder";
  }
  return "?";
}

namespace {
std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, text, sizeof text);
  return text;
}
}  // namespace

struct ClipWriter::Impl {
  ClipFormat format = ClipFormat::Gif;
  std::string path, partial;  // the destination and the file written until close()
  int width = 0, height = 0, frames = 0;
  double fps = 24;
  bool closed = false;
  // Encoder and muxer (GIF, MP4).
  AVFormatContext* mux = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;  // the encoder's input (yuv420p for MP4)
  SwsContext* sws = nullptr;
  // GIF: the palette filter graph (rgba in, pal8 out).
  AVFilterGraph* graph = nullptr;
  AVFilterContext* source = nullptr;
  AVFilterContext* sink = nullptr;

  ~Impl() {
    if (graph) avfilter_graph_free(&graph);
    if (sws) sws_freeContext(sws);
    if (frame) av_frame_free(&frame);
    if (packet) av_packet_free(&packet);
    if (codec) avcodec_free_context(&codec);
    if (mux) {
      if (mux->pb) avio_closep(&mux->pb);
      avformat_free_context(mux);
    }
    std::error_code ec;
    if (!closed && !partial.empty()) fs::remove(partial, ec);
  }

  // Sends one frame (or nullptr: the end) to the encoder and writes the packets it gives back.
  std::string encode(AVFrame* f) {
    int r = avcodec_send_frame(codec, f);
    if (r < 0) return "the encoder refused a frame: " + av_message(r);
    for (;;) {
      r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return {};
      if (r < 0) return "encoding failed: " + av_message(r);
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      r = av_interleaved_write_frame(mux, packet);
      if (r < 0) return "cannot write " + path + ": " + av_message(r);
    }
  }

  // Encodes every frame the palette graph has ready.
  std::string drain_graph() {
    AVFrame* out = av_frame_alloc();
    std::string err;
    for (;;) {
      const int r = av_buffersink_get_frame(sink, out);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) break;
      if (r < 0) {
        err = "the GIF palette failed: " + av_message(r);
        break;
      }
      out->pict_type = AV_PICTURE_TYPE_NONE;
      err = encode(out);
      av_frame_unref(out);
      if (!err.empty()) break;
    }
    av_frame_free(&out);
    return err;
  }

  std::string open_muxer(const char* muxer_name, const AVCodec* c) {
    int r = avformat_alloc_output_context2(&mux, nullptr, muxer_name, partial.c_str());
    if (r < 0 || !mux) return std::string("cannot make a ") + muxer_name + " file: " + av_message(r);
    stream = avformat_new_stream(mux, nullptr);
    if (!stream) return "cannot add a video stream";
    if (mux->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    r = avcodec_open2(codec, c, nullptr);
    if (r < 0) return std::string("cannot open the ") + c->name + " encoder: " + av_message(r);
    avcodec_parameters_from_context(stream->codecpar, codec);
    stream->time_base = codec->time_base;
    stream->avg_frame_rate = codec->framerate;
    r = avio_open(&mux->pb, partial.c_str(), AVIO_FLAG_WRITE);
    if (r < 0) return "cannot write " + path + ": " + av_message(r);
    r = avformat_write_header(mux, nullptr);
    if (r < 0) return "cannot write " + path + ": " + av_message(r);
    packet = av_packet_alloc();
    return {};
  }

  std::string open_gif() {
    const AVCodec* c = avcodec_find_encoder(AV_CODEC_ID_GIF);
    if (!c) return "this FFmpeg has no GIF encoder";
    codec = avcodec_alloc_context3(c);
    codec->width = width;
    codec->height = height;
    codec->pix_fmt = AV_PIX_FMT_PAL8;
    codec->time_base = AVRational{1, 100};  // GIF delays are hundredths of a second
    codec->framerate = av_d2q(fps, 100000);
    if (std::string e = open_muxer("gif", c); !e.empty()) return e;
    // rgba -> split -> palettegen (the whole clip's colours) -> paletteuse -> pal8.
    graph = avfilter_graph_alloc();
    char args[256];
    std::snprintf(args, sizeof args, "video_size=%dx%d:pix_fmt=%d:time_base=1/100:pixel_aspect=1/1", width, height,
                  int(AV_PIX_FMT_RGBA));
    int r = avfilter_graph_create_filter(&source, avfilter_get_by_name("buffer"), "in", args, nullptr, graph);
    if (r < 0) return "cannot make the GIF palette graph: " + av_message(r);
    r = avfilter_graph_create_filter(&sink, avfilter_get_by_name("buffersink"), "out", nullptr, nullptr, graph);
    if (r < 0) return "cannot make the GIF palette graph: " + av_message(r);
    const enum AVPixelFormat pal8[] = {AV_PIX_FMT_PAL8, AV_PIX_FMT_NONE};
    av_opt_set_int_list(sink, "pix_fmts", pal8, AV_PIX_FMT_NONE, AV_OPT_SEARCH_CHILDREN);
    AVFilterInOut* outputs = avfilter_inout_alloc();
    AVFilterInOut* inputs = avfilter_inout_alloc();
    outputs->name = av_strdup("in");
    outputs->filter_ctx = source;
    inputs->name = av_strdup("out");
    inputs->filter_ctx = sink;
    r = avfilter_graph_parse_ptr(graph, "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a",
                                 &inputs, &outputs, nullptr);
    avfilter_inout_free(&inputs);
    avfilter_inout_free(&outputs);
    if (r < 0) return "cannot make the GIF palette graph: " + av_message(r);
    r = avfilter_graph_config(graph, nullptr);
    if (r < 0) return "cannot make the GIF palette graph: " + av_message(r);
    frame = av_frame_alloc();
    return {};
  }

  std::string open_mp4() {
    if (width % 2 || height % 2) return "an MP4's width and height must be even, not " + std::to_string(width) + "x" + std::to_string(height);
    const AVCodec* c = avcodec_find_encoder_by_name("libx264");
    if (!c) c = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (!c) return "this FFmpeg has no H.264 encoder";
    codec = avcodec_alloc_context3(c);
    codec->width = width;
    codec->height = height;
    codec->pix_fmt = AV_PIX_FMT_YUV420P;
    codec->framerate = av_d2q(fps, 100000);
    codec->time_base = av_inv_q(codec->framerate);
    codec->gop_size = 48;
    av_opt_set(codec->priv_data, "crf", "20", 0);
    av_opt_set(codec->priv_data, "preset", "medium", 0);
    if (std::string e = open_muxer("mp4", c); !e.empty()) return e;
    frame = av_frame_alloc();
    frame->format = AV_PIX_FMT_YUV420P;
    frame->width = width;
    frame->height = height;
    if (av_frame_get_buffer(frame, 0) < 0) return "out of memory for a " + std::to_string(width) + "x" + std::to_string(height) + " frame";
    sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr);
    if (!sws) return "cannot convert RGBA to yuv420p";
    return {};
  }
};

ClipWriter::ClipWriter() = default;
ClipWriter::~ClipWriter() = default;
ClipWriter::ClipWriter(ClipWriter&&) noexcept = default;
ClipWriter& ClipWriter::operator=(ClipWriter&&) noexcept = default;
int ClipWriter::frames() const { return impl_ ? impl_->frames : 0; }

std::string ClipWriter::open(const std::string& path, ClipFormat format, int width, int height, double fps) {
  impl_ = std::make_unique<Impl>();
  Impl& I = *impl_;
  I.format = format;
  I.path = path;
  I.width = width;
  I.height = height;
  I.fps = fps;
  if (width < 1 || height < 1 || !(fps > 0)) return "a clip needs a size and a frame rate";
  av_log_set_level(AV_LOG_ERROR);
  if (format == ClipFormat::PngFolder) {
    std::error_code ec;
    fs::create_directories(path, ec);
    if (ec || !fs::is_directory(path)) return "cannot make the folder " + path + ": " + ec.message();
    return {};
  }
  I.partial = path + ".partial";
  return format == ClipFormat::Gif ? I.open_gif() : I.open_mp4();
}

std::string ClipWriter::add_frame(const unsigned char* rgba) {
  if (!impl_) return "the clip is not open";
  Impl& I = *impl_;
  const int k = I.frames++;
  if (I.format == ClipFormat::PngFolder) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k + 1);
    const std::string file = (fs::path(I.path) / name).string();
    if (!stbi_write_png(file.c_str(), I.width, I.height, 4, rgba, I.width * 4)) return "cannot write " + file;
    return {};
  }
  if (I.format == ClipFormat::Gif) {
    AVFrame* f = av_frame_alloc();
    f->format = AV_PIX_FMT_RGBA;
    f->width = I.width;
    f->height = I.height;
    f->pts = std::llround(k * 100.0 / I.fps);
    if (av_frame_get_buffer(f, 0) < 0) {
      av_frame_free(&f);
      return "out of memory for a frame";
    }
    for (int y = 0; y < I.height; ++y) std::copy_n(rgba + size_t(y) * I.width * 4, I.width * 4, f->data[0] + size_t(y) * f->linesize[0]);
    const int r = av_buffersrc_add_frame_flags(I.source, f, AV_BUFFERSRC_FLAG_KEEP_REF);
    av_frame_free(&f);
    if (r < 0) return "the GIF palette refused a frame: " + av_message(r);
    return I.drain_graph();
  }
  if (av_frame_make_writable(I.frame) < 0) return "out of memory for a frame";
  const uint8_t* src[1] = {rgba};
  const int stride[1] = {I.width * 4};
  sws_scale(I.sws, src, stride, 0, I.height, I.frame->data, I.frame->linesize);
  I.frame->pts = k;
  return I.encode(I.frame);
}

std::string ClipWriter::close() {
  if (!impl_) return "the clip is not open";
  Impl& I = *impl_;
  if (I.frames == 0) return "a clip needs at least one frame";
  if (I.format == ClipFormat::PngFolder) {
    I.closed = true;
    return {};
  }
  std::string err;
  if (I.format == ClipFormat::Gif) {
    const int r = av_buffersrc_add_frame(I.source, nullptr);  // the end: palettegen gives its palette
    if (r < 0) return "the GIF palette failed: " + av_message(r);
    err = I.drain_graph();
  }
  if (err.empty()) err = I.encode(nullptr);
  if (!err.empty()) return err;
  int r = av_write_trailer(I.mux);
  if (r < 0) return "cannot finish " + I.path + ": " + av_message(r);
  avio_closep(&I.mux->pb);
  std::error_code ec;
  fs::rename(I.partial, I.path, ec);
  if (ec) return "cannot write " + I.path + ": " + ec.message();
  I.closed = true;
  return {};
}

}  // namespace paperfold::io
