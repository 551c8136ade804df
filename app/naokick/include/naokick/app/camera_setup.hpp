#pragma once
// A camera for the module's vision: image files (rendered, recorded, or the physics body's
// --camera-image) or a V4L2 device, behind the supervisor that reopens it and logs its events.

#include <memory>
#include <string>

#include "naokick/vision/camera_supervisor.hpp"
#include "naokick/vision/capture_settings.hpp"

namespace naokick::app {

/// `images` if given, else `device`; null when neither is. `which` names it in the log.
std::unique_ptr<vision::CameraSupervisor> cameraSupervisor(const std::string& device,
                                                           const std::string& images,
                                                           const vision::CaptureSettings& capture,
                                                           const char* which);

}  // namespace naokick::app
