#include "app/frames/frame_sink.hpp"

#include <cctype>
#include <stdexcept>
#include <string>

namespace ff {

FrameSinks::FrameSinks(std::vector<std::unique_ptr<FrameSink>> sinks) : sinks_(std::move(sinks)) {
  if (sinks_.empty()) throw std::invalid_argument("frame output: no sink given");
  for (const auto& sink : sinks_) {
    if (!sink) throw std::invalid_argument("frame output: null sink");
    if (sink->width_px() != sinks_.front()->width_px() || sink->height_px() != sinks_.front()->height_px()) {
      throw std::invalid_argument("frame output: sinks of different frame sizes (" +
                                  std::to_string(sinks_.front()->width_px()) + "x" +
                                  std::to_string(sinks_.front()->height_px()) + " and " +
                                  std::to_string(sink->width_px()) + "x" + std::to_string(sink->height_px()) + ")");
    }
  }
}

void FrameSinks::write(const std::uint8_t* rgba) {
  for (auto& sink : sinks_) sink->write(rgba);
}

void FrameSinks::finish() {
  for (auto& sink : sinks_) sink->finish();
}

bool is_video_path(const std::filesystem::path& out) {
  std::string extension = out.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".mp4";
}

void check_output_path(const std::filesystem::path& out, const std::string& option) {
  if (is_video_path(out) || !out.has_extension()) return;
  std::error_code error;
  if (std::filesystem::is_directory(out, error)) return;
  throw std::invalid_argument(option + " " + out.string() + ": unknown output type '" + out.extension().string() +
                              "'; give FILE.mp4 for a video or a folder name without an extension for PNG frames");
}

}  // namespace ff
