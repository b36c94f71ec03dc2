#pragma once
// Test support for test_video_writer: decodes a video file with libavformat/libavcodec
// (independently of VideoWriter) into 8-bit 4:2:0 planes, and converts limited-range Y'CbCr
// to R'G'B' with a chosen matrix.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

namespace ff::test {

struct DecodedVideo {
  int width = 0, height = 0;
  AVPixelFormat pix_fmt = AV_PIX_FMT_NONE;
  AVColorSpace matrix = AVCOL_SPC_UNSPECIFIED;
  AVColorRange range = AVCOL_RANGE_UNSPECIFIED;
  AVColorPrimaries primaries = AVCOL_PRI_UNSPECIFIED;
  AVColorTransferCharacteristic transfer = AVCOL_TRC_UNSPECIFIED;
  AVRational time_base{0, 1}, avg_frame_rate{0, 1};
  std::int64_t stream_duration = 0, stream_frames = 0, format_duration_us = 0;
  std::vector<std::int64_t> pts;                   // per decoded frame, in presentation order
  std::vector<std::vector<std::uint8_t>> y, u, v;  // packed planes per frame
};

inline void need(int libav_result, const char* what) {
  if (libav_result < 0) throw std::runtime_error(std::string("decoding: ") + what + " failed");
}

inline void keep_frame(const AVFrame& f, DecodedVideo& out) {
  out.pts.push_back(f.best_effort_timestamp);
  const auto plane = [&](int i, int w, int h) {
    std::vector<std::uint8_t> packed(static_cast<std::size_t>(w * h));
    for (int row = 0; row < h; ++row) std::copy_n(f.data[i] + row * f.linesize[i], w, &packed[row * w]);
    return packed;
  };
  out.y.push_back(plane(0, f.width, f.height));
  out.u.push_back(plane(1, f.width / 2, f.height / 2));
  out.v.push_back(plane(2, f.width / 2, f.height / 2));
  out.pix_fmt = static_cast<AVPixelFormat>(f.format);
  out.matrix = f.colorspace;
  out.range = f.color_range;
  out.primaries = f.color_primaries;
  out.transfer = f.color_trc;
}

inline DecodedVideo decode(const std::filesystem::path& file) {
  DecodedVideo out;
  AVFormatContext* format = nullptr;
  need(avformat_open_input(&format, file.c_str(), nullptr, nullptr), "avformat_open_input");
  need(avformat_find_stream_info(format, nullptr), "avformat_find_stream_info");
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  need(index, "av_find_best_stream");
  const AVStream* stream = format->streams[index];
  out.time_base = stream->time_base;
  out.avg_frame_rate = stream->avg_frame_rate;
  out.stream_duration = stream->duration;
  out.stream_frames = stream->nb_frames;
  out.format_duration_us = format->duration;
  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!decoder) throw std::runtime_error("decoding: no decoder");
  AVCodecContext* codec = avcodec_alloc_context3(decoder);
  need(avcodec_parameters_to_context(codec, stream->codecpar), "avcodec_parameters_to_context");
  codec->thread_count = 1;
  need(avcodec_open2(codec, decoder, nullptr), "avcodec_open2");
  out.width = codec->width;
  out.height = codec->height;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const auto receive_all = [&] {
    while (avcodec_receive_frame(codec, frame) == 0) {
      keep_frame(*frame, out);
      av_frame_unref(frame);
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) need(avcodec_send_packet(codec, packet), "avcodec_send_packet");
    av_packet_unref(packet);
    receive_all();
  }
  need(avcodec_send_packet(codec, nullptr), "flushing the decoder");
  receive_all();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
  return out;
}

// Limited-range Y'CbCr to R'G'B' (0..255) for a matrix with luma weights kr, kb. ITU-R BT.709-6
// part 2: luma weights kr 0.2126, kb 0.0722 (section 3), 8-bit codes Y' 16..235 and Cb, Cr
// 16..240 (section 4); ITU-R BT.601 has kr 0.299, kb 0.114.
struct Matrix {
  double kr, kb;
};
constexpr Matrix kBt709{0.2126, 0.0722}, kBt601{0.299, 0.114};

struct RgbD {
  double r, g, b;
};
inline RgbD to_rgb(int y, int cb, int cr, Matrix m) {
  const double luma = (y - 16) / 219.0, pb = (cb - 128) / 224.0, pr = (cr - 128) / 224.0;
  const double r = luma + 2.0 * (1.0 - m.kr) * pr;
  const double b = luma + 2.0 * (1.0 - m.kb) * pb;
  const double g = (luma - m.kr * r - m.kb * b) / (1.0 - m.kr - m.kb);
  return {255.0 * r, 255.0 * g, 255.0 * b};
}

}  // namespace ff::test
