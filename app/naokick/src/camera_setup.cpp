#include "naokick/app/camera_setup.hpp"

#include <spdlog/spdlog.h>

#include "naokick/vision/image_file_source.hpp"
#include "naokick/vision/v4l2_source.hpp"

namespace naokick::app {

std::unique_ptr<vision::CameraSupervisor> cameraSupervisor(const std::string& device,
                                                           const std::string& images,
                                                           const vision::CaptureSettings& capture,
                                                           const char* which) {
  std::unique_ptr<vision::FrameSource> source;
  if (!images.empty()) {
    vision::ImageFileSettings s;
    s.path = images;
    s.fps = capture.fps;
    s.noiseSigma = 1.0;  // a still image is not a frozen camera
    source = std::make_unique<vision::ImageFileSource>(s);
  } else if (!device.empty()) {
    vision::CaptureSettings c = capture;
    c.device = device;
    source = std::make_unique<vision::V4l2Source>(c);
  } else {
    return nullptr;
  }
  const std::string name = which;
  return std::make_unique<vision::CameraSupervisor>(
      std::move(source), vision::supervisorSettings(capture), [name](const vision::CameraEvent& e) {
        const bool ok = e.kind == vision::CameraEventKind::Opened ||
                        e.kind == vision::CameraEventKind::Reopened;
        spdlog::log(ok ? spdlog::level::info : spdlog::level::warn, "{} camera: {}: {}", name,
                    vision::toString(e.kind), e.message);
      });
}

}  // namespace naokick::app
