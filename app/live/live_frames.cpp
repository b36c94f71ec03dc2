#include "app/live/live_frames.hpp"

#include <turbojpeg.h>

#include <stdexcept>

namespace ff {

std::string encode_jpeg(const std::uint8_t* rgba, int width_px, int height_px, int quality) {
  tjhandle handle = tjInitCompress();
  if (!handle) throw std::runtime_error("JPEG: cannot start libjpeg-turbo");
  unsigned char* out = nullptr;
  unsigned long size = 0;
  const int rc =
      tjCompress2(handle, rgba, width_px, 0, height_px, TJPF_RGBA, &out, &size, TJSAMP_420, quality, TJFLAG_FASTDCT);
  std::string jpeg;
  if (rc == 0) jpeg.assign(reinterpret_cast<const char*>(out), size);
  const std::string error = rc == 0 ? "" : tjGetErrorStr2(handle);
  tjFree(out);
  tjDestroy(handle);
  if (rc != 0) throw std::runtime_error("JPEG: " + error);
  return jpeg;
}

std::shared_ptr<LiveFrame> LiveFrameSlot::buffer() {
  std::lock_guard lock(mutex_);
  if (spare_ && spare_.use_count() == 1) return std::move(spare_);
  spare_.reset();
  return std::make_shared<LiveFrame>();
}

void LiveFrameSlot::publish(std::shared_ptr<LiveFrame> frame) {
  {
    std::lock_guard lock(mutex_);
    spare_ = std::move(latest_);
    latest_ = std::move(frame);
  }
  published_.notify_all();
}

void LiveFrameSlot::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  published_.notify_all();
}

long long LiveFrameSlot::latest_frame() const {
  std::lock_guard lock(mutex_);
  return latest_ ? latest_->frame : -1;
}

long long LiveFrameSlot::wait_published(long long after, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  published_.wait_for(lock, timeout, [&] { return closed_ || (latest_ && latest_->frame > after); });
  return latest_ ? latest_->frame : -1;
}

bool LiveFrameSlot::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

LiveFrameSlot::Encoded LiveFrameSlot::wait_newer(long long after, std::chrono::milliseconds timeout) {
  std::shared_ptr<LiveFrame> frame;
  {
    std::unique_lock lock(mutex_);
    const bool ready =
        published_.wait_for(lock, timeout, [&] { return closed_ || (latest_ && latest_->frame > after); });
    if (!ready || closed_) return {};
    if (jpeg_frame_ == latest_->frame) return {jpeg_frame_, latest_->input_seq, jpeg_};
    frame = latest_;  // held by this client while it encodes, so the GL thread does not reuse it
  }
  auto jpeg =
      std::make_shared<const std::string>(encode_jpeg(frame->rgba.data(), frame->width_px, frame->height_px, quality_));
  std::lock_guard lock(mutex_);
  if (frame->frame > jpeg_frame_) {
    jpeg_frame_ = frame->frame;
    jpeg_ = jpeg;
  }
  return {frame->frame, frame->input_seq, std::move(jpeg)};
}

}  // namespace ff
