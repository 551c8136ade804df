#pragma once
// The physics body's camera: every few frames, the view of one head camera rendered from where
// the body really is — the camera placed by the measured head joints on the simulated torso, the
// ball where the physics has it, both in the {R} of the simulated soles — and written to an
// image file (a temporary file renamed over it, so a reader never sees half an image). naokick's
// image-file camera source reads the file anew at every grab, so the module sees the body it
// moves. Synthetic: the renderer's field, ball and lens (docs/fakelola.md).

#include <cstdint>
#include <filesystem>
#include <memory>

#include "naokick/config/config_dir.hpp"
#include "naokick/fakelola/sensor_source.hpp"
#include "naokick/physics/sim_source.hpp"
#include "naokick/vision_offline/scene_renderer.hpp"

namespace naokick::sim_camera {

struct SimCameraOptions {
  std::filesystem::path imagePath;  // a .png file
  int everyFrames = 8;              // 96 ms: about 10 images a second of simulated time
  model::Camera camera = model::Camera::Bottom;
};

class SimCamera {
 public:
  /// Loads the robot model and camera.yaml from `configDir`. Throws config::ConfigError or
  /// std::invalid_argument (a path that is not a .png, everyFrames < 1).
  SimCamera(const config::ConfigDir& configDir, SimCameraOptions options);
  ~SimCamera();
  /// After frame `frame` was made: renders and writes when it is due. Throws std::runtime_error
  /// naming the file when it cannot be written.
  void onFrame(std::uint64_t frame, const physics::SimSource& sim);
  std::uint64_t written() const { return written_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SimCameraOptions options_;
  std::uint64_t written_ = 0;
};

/// The {R} of the simulated feet in the world: their midpoint on the ground, their mean heading.
Eigen::Isometry3d robotFrameInWorld(const physics::SimBody& body);

/// A SimSource with its camera: every frame passes through, then the camera sees it.
class SimSourceWithCamera final : public fakelola::SensorSource {
 public:
  SimSourceWithCamera(std::unique_ptr<physics::SimSource> sim, std::unique_ptr<SimCamera> camera)
      : sim_(std::move(sim)), camera_(std::move(camera)) {}
  std::span<const char> nextFrame(std::uint64_t frame) override;
  void command(const lola::ActuatorFrame& reply, std::uint16_t keyMask) override {
    sim_->command(reply, keyMask);
  }
  lola::JointArray<float> measuredPosition() const override { return sim_->measuredPosition(); }
  void nameRobot(std::string_view bodyId, std::string_view headId) override {
    sim_->nameRobot(bodyId, headId);
  }
  physics::SimSource& sim() { return *sim_; }
  const SimCamera& camera() const { return *camera_; }

 private:
  std::unique_ptr<physics::SimSource> sim_;
  std::unique_ptr<SimCamera> camera_;
};

}  // namespace naokick::sim_camera
