// H.264 MP4 writing with libavcodec/libavformat (libx264 when present, else Debian's built-in
// H.264 encoder), the encoding thread, and the read-back used by the tests.
#include "render/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <utility>

#include "render/render_error.h"

namespace flotilla::render {
namespace {

std::string av_text(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

struct VideoEncoder::Av {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  bool header_written = false;

  ~Av() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr && !(format->oformat->flags & AVFMT_NOFILE)) {
        avio_closep(&format->pb);
      }
      avformat_free_context(format);
    }
  }

  // Sends `f` (nullptr: flush) and writes every packet that comes out. Each packet lasts one frame.
  void encode(const AVFrame* f, const std::string& path) {
    int r = avcodec_send_frame(codec, f);
    if (r < 0) throw RenderError("cannot encode video '" + path + "': " + av_text(r));
    for (;;) {
      r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      if (r < 0) throw RenderError("cannot encode video '" + path + "': " + av_text(r));
      packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      r = av_interleaved_write_frame(format, packet);
      if (r < 0) throw RenderError("cannot write video '" + path + "': " + av_text(r));
    }
  }
};

std::string h264_encoder_name() {
  const AVCodec* c = avcodec_find_encoder_by_name("libx264");
  if (c == nullptr) c = avcodec_find_encoder(AV_CODEC_ID_H264);
  return c == nullptr ? std::string() : std::string(c->name);
}

VideoEncoder::VideoEncoder(const std::string& path, const VideoSettings& s)
    : av_(std::make_unique<Av>()), path_(path) {
  if (s.width <= 0 || s.height <= 0 || s.width % 2 != 0 || s.height % 2 != 0) {
    throw RenderError("a video needs an even width and height (yuv420p), not " +
                      std::to_string(s.width) + "x" + std::to_string(s.height));
  }
  if (s.fps < 1 || s.fps > 240) throw RenderError("--fps must be 1..240 frames per second");
  const std::string name = h264_encoder_name();
  const AVCodec* codec = name.empty() ? nullptr : avcodec_find_encoder_by_name(name.c_str());
  if (codec == nullptr) {
    throw RenderError("this libavcodec has no H.264 encoder (install libavcodec-extra or libx264)");
  }
  // libav's informational lines (x264's statistics) are not for our users; errors still show.
  av_log_set_level(AV_LOG_ERROR);
  Av& a = *av_;
  int r = avformat_alloc_output_context2(&a.format, nullptr, "mp4", path.c_str());
  if (r < 0 || a.format == nullptr) {
    throw RenderError("cannot write video '" + path + "': " + av_text(r));
  }
  a.stream = avformat_new_stream(a.format, nullptr);
  a.codec = avcodec_alloc_context3(codec);
  a.frame = av_frame_alloc();
  a.packet = av_packet_alloc();
  if (a.stream == nullptr || a.codec == nullptr || a.frame == nullptr || a.packet == nullptr) {
    throw RenderError("cannot write video '" + path + "': out of memory");
  }
  a.codec->width = s.width;
  a.codec->height = s.height;
  a.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  a.codec->time_base = AVRational{1, s.fps};
  a.codec->framerate = AVRational{s.fps, 1};
  a.codec->gop_size = 2 * s.fps;
  a.codec->max_b_frames = 2;
  a.codec->thread_count = s.threads;
  a.codec->flags |= AV_CODEC_FLAG_BITEXACT;
  if (a.format->oformat->flags & AVFMT_GLOBALHEADER) {
    a.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  AVDictionary* opts = nullptr;
  if (std::string(codec->name) == "libx264") {
    av_dict_set(&opts, "preset", s.preset.c_str(), 0);
    av_dict_set(&opts, "crf", std::to_string(s.crf).c_str(), 0);
  } else {
    // Another encoder: a bit rate for the same look (about 0.1 bit per pixel at CRF 23).
    a.codec->bit_rate = static_cast<std::int64_t>(0.1 * s.width * s.height * s.fps *
                                                  std::max(0.25, (51.0 - s.crf) / 28.0));
  }
  r = avcodec_open2(a.codec, codec, &opts);
  av_dict_free(&opts);
  if (r < 0) throw RenderError("cannot open the H.264 encoder: " + av_text(r));
  r = avcodec_parameters_from_context(a.stream->codecpar, a.codec);
  if (r < 0) throw RenderError("cannot write video '" + path + "': " + av_text(r));
  a.stream->time_base = a.codec->time_base;
  a.stream->avg_frame_rate = a.codec->framerate;
  a.stream->r_frame_rate = a.codec->framerate;
  if (!s.comment.empty()) av_dict_set(&a.format->metadata, "comment", s.comment.c_str(), 0);

  if (!(a.format->oformat->flags & AVFMT_NOFILE)) {
    r = avio_open(&a.format->pb, path.c_str(), AVIO_FLAG_WRITE);
    if (r < 0) throw RenderError("cannot write video '" + path + "': " + av_text(r));
  }
  // No encoder name or creation time in the file: the same frames give the same bytes.
  a.format->flags |= AVFMT_FLAG_BITEXACT;
  r = avformat_write_header(a.format, nullptr);
  if (r < 0) throw RenderError("cannot write video '" + path + "': " + av_text(r));
  a.header_written = true;

  a.frame->format = AV_PIX_FMT_YUV420P;
  a.frame->width = s.width;
  a.frame->height = s.height;
  r = av_frame_get_buffer(a.frame, 0);
  if (r < 0) throw RenderError("cannot allocate a video frame: " + av_text(r));
  a.sws = sws_getContext(s.width, s.height, AV_PIX_FMT_RGBA, s.width, s.height, AV_PIX_FMT_YUV420P,
                         SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (a.sws == nullptr) throw RenderError("cannot set up the RGBA to YUV conversion");
  width_ = s.width;
  height_ = s.height;
}

VideoEncoder::~VideoEncoder() {
  try {
    finish();
  } catch (const std::exception&) {
    // A destructor must not throw; the file is as complete as it could be made.
  }
}

void VideoEncoder::add_frame(const Image& image) {
  if (finished_) throw RenderError("video '" + path_ + "' is already finished");
  if (image.width != width_ || image.height != height_) {
    throw RenderError("a frame of " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " does not fit a video of " +
                      std::to_string(width_) + "x" + std::to_string(height_));
  }
  Av& a = *av_;
  int r = av_frame_make_writable(a.frame);
  if (r < 0) throw RenderError("cannot encode video '" + path_ + "': " + av_text(r));
  const std::uint8_t* src[1] = {image.rgba.data()};
  const int stride[1] = {4 * image.width};
  sws_scale(a.sws, src, stride, 0, image.height, a.frame->data, a.frame->linesize);
  a.frame->pts = frames_;
  a.encode(a.frame, path_);
  ++frames_;
}

void VideoEncoder::finish() {
  if (finished_) return;
  finished_ = true;
  Av& a = *av_;
  if (!a.header_written) return;
  a.encode(nullptr, path_);
  const int r = av_write_trailer(a.format);
  if (r < 0) throw RenderError("cannot finish video '" + path_ + "': " + av_text(r));
  avio_closep(&a.format->pb);
}

ThreadedVideoEncoder::ThreadedVideoEncoder(const std::string& path, const VideoSettings& settings,
                                           int queue_size)
    : encoder_(path, settings), queue_size_(std::max(1, queue_size)) {
  thread_ = std::thread([this] { run(); });
}

ThreadedVideoEncoder::~ThreadedVideoEncoder() {
  try {
    finish();
  } catch (const std::exception&) {
    // As VideoEncoder's destructor: never throws.
  }
  if (thread_.joinable()) thread_.join();
}

Image ThreadedVideoEncoder::take_buffer() {
  std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  if (free_.empty()) return Image();
  Image image = std::move(free_.back());
  free_.pop_back();
  return image;
}

void ThreadedVideoEncoder::submit(Image frame) {
  std::unique_lock lock(mutex_);
  // Back-pressure: the renderer waits while the encoder is queue_size frames behind.
  changed_.wait(lock, [this] {
    return static_cast<int>(pending_.size()) < queue_size_ || error_ != nullptr;
  });
  if (error_) std::rethrow_exception(error_);
  pending_.push_back(std::move(frame));
  ++submitted_;
  changed_.notify_all();
}

void ThreadedVideoEncoder::run() {
  for (;;) {
    Image frame;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !pending_.empty() || closing_; });
      if (pending_.empty()) return;  // closing, and every frame is encoded
      frame = std::move(pending_.front());
      pending_.pop_front();
      changed_.notify_all();
    }
    try {
      encoder_.add_frame(frame);
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      pending_.clear();
      changed_.notify_all();
      return;
    }
    std::lock_guard lock(mutex_);
    // Recycled for take_buffer(): no allocation per frame once the queue is warm.
    if (static_cast<int>(free_.size()) <= queue_size_) free_.push_back(std::move(frame));
  }
}

void ThreadedVideoEncoder::finish() {
  {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
    closing_ = true;
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  encoder_.finish();  // writes what was encoded even after an error, so the file plays
  if (error_) std::rethrow_exception(error_);
}

VideoInfo probe_video(const std::string& path) {
  AVFormatContext* format = nullptr;
  int r = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
  if (r < 0) throw RenderError("cannot open video '" + path + "': " + av_text(r));
  struct Closer {
    AVFormatContext** f;
    AVCodecContext* c = nullptr;
    AVPacket* p = nullptr;
    AVFrame* fr = nullptr;
    ~Closer() {
      av_frame_free(&fr);
      av_packet_free(&p);
      avcodec_free_context(&c);
      avformat_close_input(f);
    }
  } closer{&format};
  r = avformat_find_stream_info(format, nullptr);
  if (r < 0) throw RenderError("cannot read video '" + path + "': " + av_text(r));
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) throw RenderError("video '" + path + "' has no video stream");
  const AVStream* st = format->streams[index];
  VideoInfo info;
  const AVCodecDescriptor* desc = avcodec_descriptor_get(st->codecpar->codec_id);
  info.codec = desc != nullptr ? desc->name : "?";
  const char* pf = av_get_pix_fmt_name(static_cast<AVPixelFormat>(st->codecpar->format));
  info.pixel_format = pf != nullptr ? pf : "?";
  info.width = st->codecpar->width;
  info.height = st->codecpar->height;
  info.fps = av_q2d(st->avg_frame_rate);
  info.duration_s =
      format->duration > 0 ? static_cast<double>(format->duration) / AV_TIME_BASE : 0.0;
  info.stream_duration_s =
      st->duration > 0 ? static_cast<double>(st->duration) * av_q2d(st->time_base) : 0.0;
  info.stream_frames = st->nb_frames;
  if (const AVDictionaryEntry* e = av_dict_get(format->metadata, "comment", nullptr, 0)) {
    info.comment = e->value;
  }

  const AVCodec* decoder = avcodec_find_decoder(st->codecpar->codec_id);
  if (decoder == nullptr) throw RenderError("no decoder for video '" + path + "'");
  closer.c = avcodec_alloc_context3(decoder);
  closer.p = av_packet_alloc();
  closer.fr = av_frame_alloc();
  if (closer.c == nullptr || closer.p == nullptr || closer.fr == nullptr) {
    throw RenderError("out of memory decoding '" + path + "'");
  }
  avcodec_parameters_to_context(closer.c, st->codecpar);
  r = avcodec_open2(closer.c, decoder, nullptr);
  if (r < 0) throw RenderError("cannot open the decoder: " + av_text(r));
  auto drain = [&] {
    while (avcodec_receive_frame(closer.c, closer.fr) == 0) {
      ++info.decoded_frames;
      av_frame_unref(closer.fr);
    }
  };
  while (av_read_frame(format, closer.p) >= 0) {
    if (closer.p->stream_index == index) {
      if (avcodec_send_packet(closer.c, closer.p) < 0) ++info.decode_errors;
      drain();
    }
    av_packet_unref(closer.p);
  }
  avcodec_send_packet(closer.c, nullptr);
  drain();
  return info;
}

}  // namespace flotilla::render
