#include "app/frames/video_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <system_error>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace ff {

namespace {

constexpr int kMaxSidePx = 16384;
constexpr int kMaxThreads = 16;  // libx264 warns that more than 16 threads are not recommended
// x264_preset_names in x264.h (x264 0.164), fastest first.
constexpr std::array<std::string_view, 10> kPresets = {"ultrafast", "superfast", "veryfast", "faster",   "fast",
                                                       "medium",    "slow",      "slower",   "veryslow", "placebo"};

std::string av_error_text(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);  // fills a generic text when libav has none
  return text;
}

// Lowers libav's process-wide log level to warnings once (x264 logs its banner and
// statistics at "info"), without raising a level someone has already lowered.
void quiet_libav_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (av_log_get_level() > AV_LOG_WARNING) av_log_set_level(AV_LOG_WARNING);
  });
}

void validate(int width_px, int height_px, FrameRate fps, int crf, std::string_view preset, int threads) {
  const auto bad = [](const std::string& why) { throw std::invalid_argument("video: " + why); };
  const std::string size = std::to_string(width_px) + "x" + std::to_string(height_px);
  if (width_px < 2 || height_px < 2 || width_px > kMaxSidePx || height_px > kMaxSidePx) {
    bad("frame size " + size + " is outside 2..16384 pixels per side");
  }
  if (width_px % 2 != 0 || height_px % 2 != 0) {
    bad("frame size " + size + " has an odd side; yuv420p needs even width and height");
  }
  if (fps.numerator <= 0 || fps.denominator <= 0) {
    bad("frame rate " + std::to_string(fps.numerator) + "/" + std::to_string(fps.denominator) +
        " must have a positive numerator and denominator");
  }
  if (crf < 0 || crf > 51) bad("crf " + std::to_string(crf) + " is outside 0..51");
  if (std::find(kPresets.begin(), kPresets.end(), preset) == kPresets.end()) {
    std::string names;
    for (const auto name : kPresets) names += (names.empty() ? "" : ", ") + std::string(name);
    bad("unknown x264 preset \"" + std::string(preset) + "\" (one of " + names + ")");
  }
  if (threads < 1 || threads > kMaxThreads) {
    bad("encoder thread count " + std::to_string(threads) + " is outside 1..16");
  }
}

}  // namespace

// Owns every libav object of one writer; releasing it closes the temporary file.
struct VideoWriter::Libav {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;  // owned by format
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;

  Libav() = default;
  Libav(const Libav&) = delete;
  Libav& operator=(const Libav&) = delete;
  ~Libav() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(sws);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

VideoWriter::VideoWriter(std::filesystem::path final_path, int width_px, int height_px, FrameRate fps, int crf,
                         std::string_view preset, int threads)
    : final_path_(std::move(final_path)), width_px_(width_px), height_px_(height_px) {
  validate(width_px, height_px, fps, crf, preset, threads);
  temp_path_ = final_path_;
  temp_path_ += ".tmp-" + std::to_string(::getpid());
  quiet_libav_once();
  av_ = std::make_unique<Libav>();
  Libav& av = *av_;

  // The container is named explicitly: the temporary name has no .mp4 extension.
  check(avformat_alloc_output_context2(&av.format, nullptr, "mp4", temp_path_.c_str()),
        "avformat_alloc_output_context2(mp4)");
  const AVCodec* x264 = avcodec_find_encoder_by_name("libx264");
  if (!x264) fail("this libavcodec has no libx264 encoder");
  av.codec = avcodec_alloc_context3(x264);
  if (!av.codec) fail("avcodec_alloc_context3: out of memory");
  AVCodecContext& c = *av.codec;
  c.width = width_px;
  c.height = height_px;
  c.sample_aspect_ratio = AVRational{1, 1};
  c.pix_fmt = AV_PIX_FMT_YUV420P;
  c.time_base = AVRational{fps.denominator, fps.numerator};  // one tick per frame
  c.framerate = AVRational{fps.numerator, fps.denominator};
  c.thread_count = threads;
  c.color_range = AVCOL_RANGE_MPEG;
  c.colorspace = AVCOL_SPC_BT709;
  c.color_primaries = AVCOL_PRI_BT709;
  c.color_trc = AVCOL_TRC_IEC61966_2_1;
  if (av.format->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  check(av_opt_set(c.priv_data, "preset", std::string(preset).c_str(), 0), "av_opt_set(preset)");
  check(av_opt_set_double(c.priv_data, "crf", crf, 0), "av_opt_set(crf)");
  check(avcodec_open2(&c, x264, nullptr), "avcodec_open2(libx264)");

  av.stream = avformat_new_stream(av.format, nullptr);
  if (!av.stream) fail("avformat_new_stream: out of memory");
  av.stream->time_base = c.time_base;  // a hint: the muxer may pick a finer one
  av.stream->avg_frame_rate = c.framerate;
  check(avcodec_parameters_from_context(av.stream->codecpar, &c), "avcodec_parameters_from_context");

  av.sws = sws_getContext(width_px, height_px, AV_PIX_FMT_RGBA, width_px, height_px, AV_PIX_FMT_YUV420P,
                          SWS_BILINEAR | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
  if (!av.sws) fail("sws_getContext(rgba -> yuv420p) failed");
  // RGB input is full range; the output matrix is BT.709 into limited range. The input
  // table argument is ignored for RGB input. Brightness 0, contrast and saturation 1 (16.16).
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  if (sws_setColorspaceDetails(av.sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16) < 0) {
    fail("sws_setColorspaceDetails(BT.709, limited range) failed");
  }

  av.frame = av_frame_alloc();
  av.packet = av_packet_alloc();
  if (!av.frame || !av.packet) fail("av_frame_alloc/av_packet_alloc: out of memory");
  av.frame->format = AV_PIX_FMT_YUV420P;
  av.frame->width = width_px;
  av.frame->height = height_px;
  av.frame->color_range = c.color_range;
  av.frame->colorspace = c.colorspace;
  av.frame->color_primaries = c.color_primaries;
  av.frame->color_trc = c.color_trc;
  check(av_frame_get_buffer(av.frame, 0), "av_frame_get_buffer");

  check(avio_open(&av.format->pb, temp_path_.c_str(), AVIO_FLAG_WRITE), "avio_open");
  // faststart moves the index to the front in av_write_trailer by rewriting the temporary
  // file; the final name still appears only after that.
  AVDictionary* options = nullptr;
  check(av_dict_set(&options, "movflags", "+faststart", 0), "av_dict_set(movflags)");
  const int header = avformat_write_header(av.format, &options);
  const int unused_options = av_dict_count(options);
  av_dict_free(&options);
  check(header, "avformat_write_header");
  if (unused_options != 0) fail("the mp4 muxer did not accept movflags=+faststart");
}

VideoWriter::~VideoWriter() {
  if (finished_) return;
  av_.reset();
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);
}

void VideoWriter::fail(const std::string& what) {
  av_.reset();
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);
  throw IoError("cannot write " + final_path_.string() + ": " + what);
}

void VideoWriter::check(int libav_result, const char* call) {
  if (libav_result < 0) fail(std::string(call) + ": " + av_error_text(libav_result));
}

void VideoWriter::send_and_drain(bool flush) {
  Libav& av = *av_;
  check(avcodec_send_frame(av.codec, flush ? nullptr : av.frame), "avcodec_send_frame");
  for (;;) {
    const int received = avcodec_receive_packet(av.codec, av.packet);
    if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
    check(received, "avcodec_receive_packet");
    // Every frame lasts one tick; without it the last frame would get no duration.
    if (av.packet->duration == 0) av.packet->duration = 1;
    av_packet_rescale_ts(av.packet, av.codec->time_base, av.stream->time_base);
    av.packet->stream_index = av.stream->index;
    check(av_interleaved_write_frame(av.format, av.packet), "av_interleaved_write_frame");
  }
}

void VideoWriter::write(const std::uint8_t* rgba) {
  if (finished_ || !av_) throw std::logic_error("video: write() after finish() or after a failure");
  if (!rgba) throw std::invalid_argument("video: null frame data");
  Libav& av = *av_;
  check(av_frame_make_writable(av.frame), "av_frame_make_writable");
  const std::uint8_t* const planes[1] = {rgba};
  const int strides[1] = {4 * width_px_};
  const auto start = std::chrono::steady_clock::now();
  const int rows = sws_scale(av.sws, planes, strides, 0, height_px_, av.frame->data, av.frame->linesize);
  conversion_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (rows != height_px_) {
    fail("sws_scale converted " + std::to_string(rows) + " of " + std::to_string(height_px_) + " rows");
  }
  av.frame->pts = frames_;
  send_and_drain(false);
  ++frames_;
}

void VideoWriter::finish() {
  if (finished_ || !av_) throw std::logic_error("video: finish() twice or after a failure");
  if (frames_ == 0) {
    av_.reset();
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
    throw std::logic_error("video: finish() without any frame; " + final_path_.string() + " is not written");
  }
  send_and_drain(true);
  check(av_write_trailer(av_->format), "av_write_trailer");
  check(avio_closep(&av_->format->pb), "avio_close");
  av_.reset();

  const int fd = ::open(temp_path_.c_str(), O_RDONLY);
  if (fd < 0) fail("reopening for fsync: " + std::string(std::strerror(errno)));
  if (::fsync(fd) != 0) {
    const std::string error = std::strerror(errno);
    ::close(fd);
    fail("fsync: " + error);
  }
  ::close(fd);
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    fail("renaming the temporary file: " + std::string(std::strerror(errno)));
  }
  finished_ = true;
  // Make the rename itself durable.
  const auto folder = final_path_.has_parent_path() ? final_path_.parent_path() : std::filesystem::path(".");
  const int folder_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (folder_fd >= 0) {
    ::fsync(folder_fd);
    ::close(folder_fd);
  }
}

}  // namespace ff
