// The camera sources without a camera: the V4L2 source's checks of the device path and its
// frame layouts, image folders (order, looping, pacing on a fake clock, errors), the frame
// health monitor (stall, freeze), the supervisor's reopen back-off against a scripted source,
// and the `capture:` section of camera.yaml.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "naokick/config/config_error.hpp"
#include "naokick/vision/camera_supervisor.hpp"
#include "naokick/vision/capture_settings.hpp"
#include "naokick/vision/frame_health.hpp"
#include "naokick/vision/image_file_source.hpp"
#include "naokick/vision/v4l2_source.hpp"
#include "naokick/vision_offline/scene_renderer.hpp"
#include "temp_dir.hpp"

namespace nv = naokick::vision;
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

const fs::path kConfigDir = NAOKICK_CONFIG_DIR;
const Clock::time_point kT0{};  // the tests' own time line

using naokick::test::TempDir;

/// A 640×480 BGR image, different for every `seed`.
cv::Mat testImage(int seed, int width = nv::kFrameWidth, int height = nv::kFrameHeight) {
  cv::Mat bgr(height, width, CV_8UC3);
  cv::RNG rng(static_cast<std::uint64_t>(seed) + 1);
  rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);
  return bgr;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// --- V4L2 ---------------------------------------------------------------------------------

std::string v4l2OpenError(const fs::path& device) {
  nv::CaptureSettings s;
  s.device = device;
  nv::V4l2Source source(s);
  const nv::OpenResult r = source.open();
  EXPECT_FALSE(r.ok) << device;
  EXPECT_FALSE(source.isOpen());
  return r.message;
}

TEST(V4l2Source, MissingPathIsNoSuchDevice) {
  TempDir dir{"sources"};
  const fs::path device = dir / "video9";
  EXPECT_EQ(v4l2OpenError(device), "no such device: " + device.string());
  EXPECT_EQ(nv::checkVideoDevice(device).value_or(""), "no such device: " + device.string());
}

TEST(V4l2Source, DanglingSymlinkNamesItsTarget) {
  TempDir dir{"sources"};
  const fs::path link = dir / "video-top";
  fs::create_symlink(dir / "video3", link);
  EXPECT_EQ(v4l2OpenError(link), "no such device: " + link.string() + " (a symlink to " +
                                     (dir / "video3").string() + ", which does not exist)");
}

TEST(V4l2Source, RegularFileIsNotAVideoDevice) {
  TempDir dir{"sources"};
  const fs::path file = dir / "video0";
  std::ofstream(file) << "not a camera";
  EXPECT_EQ(v4l2OpenError(file), file.string() + " is not a video device (a regular file)");
}

TEST(V4l2Source, DirectoryIsNotAVideoDevice) {
  TempDir dir{"sources"};
  EXPECT_EQ(v4l2OpenError(dir.path()),
            dir.path().string() + " is not a video device (a directory)");
}

TEST(V4l2Source, CharacterDeviceThatIsNotV4l2IsNotAVideoDevice) {
  ASSERT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(v4l2OpenError("/dev/null"),
            "/dev/null is not a video device (character device 1:3; V4L2 devices have 81)");
}

TEST(V4l2Source, GrabWhenClosedIsAnErrorNotAThrow) {
  nv::CaptureSettings s;
  s.device = "/dev/video9";
  nv::V4l2Source source(s);
  cv::Mat out;
  nv::GrabResult r;
  EXPECT_NO_THROW(r = source.grab(out));
  EXPECT_EQ(r.status, nv::GrabStatus::Error);
  EXPECT_EQ(r.message, "/dev/video9 is not open");
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(source.name(), "/dev/video9");
  EXPECT_TRUE(contains(source.describe(), "asks YUYV 640×480 at 30.0 fps")) << source.describe();
}

TEST(V4l2Source, FrameLayoutsOfTheBackend) {
  cv::Mat yuyv(nv::kFrameHeight, nv::kFrameWidth, CV_8UC2);
  cv::RNG(7).fill(yuyv, cv::RNG::UNIFORM, 0, 256);

  cv::Mat out;
  ASSERT_TRUE(nv::captureToYuyv(yuyv, out, "cam").isFrame());  // as is
  EXPECT_TRUE(sameBytes(out, yuyv));

  const cv::Mat flat = yuyv.reshape(1, 1);  // 1 × 614400 bytes, as OpenCV gives raw V4L2 buffers
  ASSERT_EQ(flat.cols, 640 * 480 * 2);
  const uchar* const buffer = out.data;
  ASSERT_TRUE(nv::captureToYuyv(flat, out, "cam").isFrame());
  EXPECT_TRUE(sameBytes(out, yuyv));
  EXPECT_EQ(out.data, buffer) << "the caller's matrix is reused";

  ASSERT_TRUE(nv::captureToYuyv(yuyv.reshape(1, 480), out, "cam").isFrame());  // 480 × 1280
  EXPECT_TRUE(sameBytes(out, yuyv));

  const cv::Mat bgr = testImage(3);  // a backend that converted to BGR anyway
  ASSERT_TRUE(nv::captureToYuyv(bgr, out, "cam").isFrame());
  EXPECT_TRUE(sameBytes(out, nv::bgrToYuyv(bgr)));

  const cv::Mat before = out.clone();
  nv::GrabResult r = nv::captureToYuyv(cv::Mat(240, 320, CV_8UC2), out, "/dev/video1");
  EXPECT_EQ(r.status, nv::GrabStatus::Error);
  EXPECT_EQ(
      r.message,
      "/dev/video1: the backend gave a 320×240 CV_8UC2 frame (153600 bytes), not YUYV 640×480");
  EXPECT_TRUE(sameBytes(out, before)) << "an error leaves the caller's frame alone";
  r = nv::captureToYuyv(cv::Mat(), out, "/dev/video1");
  EXPECT_EQ(r.message, "/dev/video1: the backend gave an empty frame");
}

// --- image files --------------------------------------------------------------------------

/// A fake clock the test moves by hand.
struct FakeClock {
  Clock::time_point now = kT0;
  nv::ImageFileSource::Now fn() {
    return [this] { return now; };
  }
};

void writeImage(const fs::path& file, const cv::Mat& bgr) {
  ASSERT_TRUE(cv::imwrite(file.string(), bgr)) << file;
}

nv::ImageFileSource unpaced(const fs::path& path, bool loop = true) {
  nv::ImageFileSettings s;
  s.path = path;
  s.fps = 0.0;
  s.loop = loop;
  return nv::ImageFileSource(s);
}

TEST(ImageFileSource, ReadsAFolderInNameOrderAsYuyv) {
  TempDir dir{"sources"};
  // Written out of order, with files that are not images beside them.
  writeImage(dir / "02.png", testImage(2));
  writeImage(dir / "00.png", testImage(0));
  writeImage(dir / "01.bmp", testImage(1));
  writeImage(dir / "03.PPM", testImage(3));
  std::ofstream(dir / "notes.txt") << "not an image";
  fs::create_directory(dir / "sub.png");

  nv::ImageFileSource source = unpaced(dir.path());
  ASSERT_TRUE(source.open().ok);
  ASSERT_EQ(source.files().size(), 4u);
  EXPECT_EQ(source.files()[0].filename(), "00.png");
  EXPECT_EQ(source.files()[1].filename(), "01.bmp");
  EXPECT_EQ(source.files()[2].filename(), "02.png");
  EXPECT_EQ(source.files()[3].filename(), "03.PPM");
  cv::Mat out;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(source.grab(out).isFrame()) << i;
    ASSERT_TRUE(nv::isYuyvFrame(out));
    EXPECT_TRUE(sameBytes(out, nv::bgrToYuyv(testImage(i)))) << i;  // png, bmp, ppm: lossless
  }
}

TEST(ImageFileSource, JpegIsReadToo) {
  TempDir dir{"sources"};
  const cv::Mat grey(nv::kFrameHeight, nv::kFrameWidth, CV_8UC3, cv::Scalar(128, 128, 128));
  writeImage(dir / "a.JPG", grey);
  writeImage(dir / "b.jpeg", grey);
  nv::ImageFileSource source = unpaced(dir.path());
  ASSERT_TRUE(source.open().ok);
  EXPECT_EQ(source.files().size(), 2u);
  cv::Mat out;
  ASSERT_TRUE(source.grab(out).isFrame());
  EXPECT_LE(cv::norm(out, nv::bgrToYuyv(grey), cv::NORM_INF), 2.0);  // JPEG of a flat grey
}

TEST(ImageFileSource, LoopsAndStopsWhenNotLooping) {
  TempDir dir{"sources"};
  for (int i = 0; i < 3; ++i) writeImage(dir / ("img" + std::to_string(i) + ".png"), testImage(i));
  cv::Mat out;

  nv::ImageFileSource looping = unpaced(dir.path(), true);
  ASSERT_TRUE(looping.open().ok);
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(looping.grab(out).isFrame()) << i;
    EXPECT_TRUE(sameBytes(out, nv::bgrToYuyv(testImage(i % 3)))) << i;
  }

  nv::ImageFileSource once = unpaced(dir.path(), false);
  ASSERT_TRUE(once.open().ok);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(once.grab(out).isFrame()) << i;
  EXPECT_TRUE(once.finished());
  const cv::Mat last = out.clone();
  EXPECT_EQ(once.grab(out).status, nv::GrabStatus::NoFrameYet);
  EXPECT_TRUE(sameBytes(out, last));
  ASSERT_TRUE(once.open().ok);  // a reopen starts at the first image again
  EXPECT_FALSE(once.finished());
  ASSERT_TRUE(once.grab(out).isFrame());
  EXPECT_TRUE(sameBytes(out, nv::bgrToYuyv(testImage(0))));
}

TEST(ImageFileSource, PacedOnTheInjectedClock) {
  TempDir dir{"sources"};
  for (int i = 0; i < 3; ++i) writeImage(dir / ("img" + std::to_string(i) + ".png"), testImage(i));
  FakeClock clock;
  nv::ImageFileSettings s;
  s.path = dir.path();
  s.fps = 10.0;  // one image every 100 ms
  nv::ImageFileSource source(s, clock.fn());
  ASSERT_TRUE(source.open().ok);
  cv::Mat out;
  auto at = [&](std::chrono::milliseconds t) {
    clock.now = kT0 + t;
    return source.grab(out).status;
  };
  using S = nv::GrabStatus;
  EXPECT_EQ(at(0ms), S::Frame);  // the first at once
  EXPECT_EQ(at(0ms), S::NoFrameYet);
  EXPECT_EQ(at(50ms), S::NoFrameYet);
  EXPECT_EQ(at(100ms), S::Frame);
  EXPECT_EQ(at(199ms), S::NoFrameYet);
  EXPECT_EQ(at(230ms), S::Frame);  // 30 ms late: stays on the grid, the next is due at 300
  EXPECT_EQ(at(299ms), S::NoFrameYet);
  EXPECT_EQ(at(300ms), S::Frame);
  EXPECT_EQ(at(750ms), S::Frame);  // 350 ms late: one image, no burst; the grid restarts
  EXPECT_EQ(at(760ms), S::NoFrameYet);
  EXPECT_EQ(at(849ms), S::NoFrameYet);
  EXPECT_EQ(at(850ms), S::Frame);
  EXPECT_EQ(source.nextIndex(), 0u) << "6 images from a folder of 3";
}

TEST(ImageFileSource, WrongSizeNamesTheFileAndIsSkipped) {
  TempDir dir{"sources"};
  writeImage(dir / "a.png", testImage(0));
  writeImage(dir / "b.png", testImage(1, 800, 600));
  writeImage(dir / "c.png", testImage(2));
  nv::ImageFileSource source = unpaced(dir.path());
  ASSERT_TRUE(source.open().ok);
  cv::Mat out;
  ASSERT_TRUE(source.grab(out).isFrame());
  const nv::GrabResult r = source.grab(out);
  EXPECT_EQ(r.status, nv::GrabStatus::Error);
  EXPECT_EQ(r.message, (dir / "b.png").string() + " is 800×600, not 640×480");
  EXPECT_TRUE(sameBytes(out, nv::bgrToYuyv(testImage(0)))) << "an error leaves the frame alone";
  ASSERT_TRUE(source.grab(out).isFrame());
  EXPECT_TRUE(sameBytes(out, nv::bgrToYuyv(testImage(2))));
}

TEST(ImageFileSource, UnreadableImageNamesTheFile) {
  TempDir dir{"sources"};
  std::ofstream(dir / "broken.png") << "this is not a PNG";
  nv::ImageFileSource source = unpaced(dir.path());
  ASSERT_TRUE(source.open().ok);
  cv::Mat out;
  const nv::GrabResult r = source.grab(out);
  EXPECT_EQ(r.status, nv::GrabStatus::Error);
  EXPECT_EQ(r.message, "unreadable image: " + (dir / "broken.png").string() +
                           " (not a PNG, JPEG, PPM/PGM or BMP file)");
}

TEST(ImageFileSource, OpenErrorsNameThePath) {
  TempDir dir{"sources"};
  auto openError = [](const fs::path& p) {
    nv::ImageFileSource source = unpaced(p);
    const nv::OpenResult r = source.open();
    EXPECT_FALSE(r.ok) << p;
    EXPECT_FALSE(source.isOpen());
    return r.message;
  };
  EXPECT_EQ(openError(dir.path()),
            "no images (png, jpg, jpeg, ppm, bmp) in directory: " + dir.path().string());
  EXPECT_EQ(openError(dir / "missing"), "no such directory: " + (dir / "missing").string());
  EXPECT_EQ(openError(dir / "missing.png"),
            "no such image file: " + (dir / "missing.png").string());
  std::ofstream(dir / "notes.txt") << "x";
  EXPECT_EQ(openError(dir / "notes.txt"),
            (dir / "notes.txt").string() + " is not an image file (png, jpg, jpeg, ppm, bmp)");
  EXPECT_EQ(openError(dir.path()),
            "no images (png, jpg, jpeg, ppm, bmp) in directory: " + dir.path().string());

  cv::Mat out;
  nv::ImageFileSource closed = unpaced(dir.path());
  EXPECT_EQ(closed.grab(out).message, dir.path().string() + " is not open");
}

TEST(ImageFileSource, SingleFileRepeatsWithOptionalNoise) {
  TempDir dir{"sources"};
  writeImage(dir / "still.png", testImage(5));
  nv::ImageFileSettings s;
  s.path = dir / "still.png";
  s.fps = 0.0;
  nv::ImageFileSource plain(s);
  ASSERT_TRUE(plain.open().ok);
  cv::Mat a, b;
  ASSERT_TRUE(plain.grab(a).isFrame());
  ASSERT_TRUE(plain.grab(b).isFrame());
  EXPECT_TRUE(sameBytes(a, b));
  EXPECT_TRUE(sameBytes(a, nv::bgrToYuyv(testImage(5))));

  s.noiseSigma = 2.0;
  nv::ImageFileSource noisy(s);
  ASSERT_TRUE(noisy.open().ok);
  ASSERT_TRUE(noisy.grab(a).isFrame());
  ASSERT_TRUE(noisy.grab(b).isFrame());
  EXPECT_FALSE(sameBytes(a, b));
  EXPECT_LT(cv::norm(a, nv::bgrToYuyv(testImage(5)), cv::NORM_L1) / a.total(), 6.0);
}

// --- frame health -------------------------------------------------------------------------

cv::Mat yuyvFrame(int seed) { return nv::bgrToYuyv(testImage(seed)); }

TEST(FrameHealth, ContentHashSeesEveryByteAndTheShape) {
  const cv::Mat f = yuyvFrame(1);
  EXPECT_EQ(nv::contentHash(f), nv::contentHash(f.clone()));
  for (const std::size_t at : {std::size_t{0}, std::size_t{1}, f.total() + 3, f.total() * 2 - 1}) {
    cv::Mat g = f.clone();
    g.data[at] ^= 1;
    EXPECT_NE(nv::contentHash(g), nv::contentHash(f)) << "byte " << at;
  }
  EXPECT_NE(nv::contentHash(f.reshape(1, 480)), nv::contentHash(f));
  const cv::Mat roi = f(cv::Rect(1, 1, 7, 3));  // not continuous, rows of 14 bytes
  EXPECT_EQ(nv::contentHash(roi), nv::contentHash(roi.clone()));
}

TEST(FrameHealth, StalledAfterTheTimeoutAndNotBefore) {
  nv::FrameHealth h;  // 1 s
  h.reset(kT0);
  EXPECT_FALSE(h.stalled(kT0));
  EXPECT_FALSE(h.stalled(kT0 + 999ms));
  EXPECT_TRUE(h.stalled(kT0 + 1000ms));
  h.onFrame(yuyvFrame(0), kT0 + 500ms);
  EXPECT_FALSE(h.stalled(kT0 + 1499ms));
  EXPECT_TRUE(h.stalled(kT0 + 1500ms));
  EXPECT_EQ(h.sinceLastFrame(kT0 + 1500ms), 1000ms);
  h.reset(kT0 + 2000ms);
  EXPECT_FALSE(h.stalled(kT0 + 2999ms));
}

TEST(FrameHealth, FrozenAfterNIdenticalFramesNotAfterNMinusOne) {
  nv::FrameHealthSettings s;
  s.frozenFrames = 30;
  nv::FrameHealth h(s);
  h.reset(kT0);
  const cv::Mat same = yuyvFrame(0);
  for (int i = 1; i <= 29; ++i) {
    h.onFrame(same, kT0 + i * 33ms);
    EXPECT_EQ(h.identicalRun(), i);
    EXPECT_FALSE(h.frozen()) << i;
  }
  h.onFrame(same.clone(), kT0 + 30 * 33ms);
  EXPECT_TRUE(h.frozen());
  h.reset(kT0 + 2s);
  EXPECT_FALSE(h.frozen());
  EXPECT_EQ(h.identicalRun(), 0);
}

TEST(FrameHealth, NoiseBreaksTheFreeze) {
  nv::FrameHealth h;  // 30 frames
  h.reset(kT0);
  cv::Mat frame = yuyvFrame(0);
  for (int i = 0; i < 29; ++i) h.onFrame(frame, kT0);
  frame.data[frame.total()] ^= 1;  // one byte of sensor noise in the middle of the frame
  h.onFrame(frame, kT0);
  EXPECT_EQ(h.identicalRun(), 1);
  EXPECT_FALSE(h.frozen());

  // A noisy still scene, as a real sensor gives it: never frozen.
  const cv::Mat bgr = testImage(9);
  for (int i = 0; i < 100; ++i) {
    h.onFrame(nv::bgrToYuyv(bgr, 1.0, static_cast<std::uint64_t>(i) + 1), kT0);
    ASSERT_FALSE(h.frozen()) << i;
  }
}

// --- supervisor ---------------------------------------------------------------------------

/// What a scripted grab does; frames are filled with `value` so tests choose equal or distinct.
struct Step {
  nv::GrabStatus status = nv::GrabStatus::Frame;
  int value = 0;
  std::string message;
  bool wrongShape = false;
};
Step frameStep(int value) { return {nv::GrabStatus::Frame, value, {}, false}; }
Step noFrameStep() { return {nv::GrabStatus::NoFrameYet, 0, {}, false}; }
Step errorStep(std::string m) { return {nv::GrabStatus::Error, 0, std::move(m), false}; }

/// Shared between the test and the source the supervisor owns.
struct Script {
  std::deque<nv::OpenResult> opens;  // empty: open succeeds
  std::deque<Step> grabs;            // empty: a new distinct frame
  std::vector<std::string> calls;
  int nextDistinct = 1000;
  bool throwOnGrab = false;
};

class ScriptedSource final : public nv::FrameSource {
 public:
  explicit ScriptedSource(std::shared_ptr<Script> script) : s_(std::move(script)) {}
  nv::OpenResult open() override {
    s_->calls.push_back("open");
    nv::OpenResult r = nv::OpenResult::success();
    if (!s_->opens.empty()) {
      r = s_->opens.front();
      s_->opens.pop_front();
    }
    open_ = r.ok;
    return r;
  }
  void close() override {
    s_->calls.push_back("close");
    open_ = false;
  }
  bool isOpen() const override { return open_; }
  nv::GrabResult grab(cv::Mat& out) override {
    s_->calls.push_back("grab");
    if (s_->throwOnGrab) throw std::runtime_error("scripted breakage");
    Step step = frameStep(s_->nextDistinct++);
    if (!s_->grabs.empty()) {
      step = s_->grabs.front();
      s_->grabs.pop_front();
    }
    switch (step.status) {
      case nv::GrabStatus::NoFrameYet:
        return nv::GrabResult::noFrameYet();
      case nv::GrabStatus::Error:
        return nv::GrabResult::error(step.message);
      case nv::GrabStatus::Frame:
        break;
    }
    if (step.wrongShape) {
      out.create(240, 320, CV_8UC2);
    } else {
      out.create(nv::kFrameHeight, nv::kFrameWidth, CV_8UC2);
    }
    out.setTo(cv::Scalar(step.value % 256, step.value / 256 % 256));
    return nv::GrabResult::frame();
  }
  const std::string& name() const override { return name_; }
  std::string describe() const override { return "scripted camera"; }

 private:
  std::shared_ptr<Script> s_;
  std::string name_ = "cam";
  bool open_ = false;
};

struct Supervised {
  std::shared_ptr<Script> script = std::make_shared<Script>();
  std::vector<nv::CameraEvent> events;
  nv::CameraSupervisor supervisor;
  cv::Mat out;

  explicit Supervised(nv::SupervisorSettings settings = {})
      : supervisor(std::make_unique<ScriptedSource>(script), settings,
                   [this](const nv::CameraEvent& e) { events.push_back(e); }) {}
  bool poll(std::chrono::milliseconds t) { return supervisor.poll(kT0 + t, out); }
  std::vector<std::string> kinds() const {
    std::vector<std::string> k;
    for (const auto& e : events) k.emplace_back(nv::toString(e.kind));
    return k;
  }
  int opens() const {
    int n = 0;
    for (const auto& c : script->calls) n += c == "open";
    return n;
  }
};

using Kinds = std::vector<std::string>;

TEST(CameraSupervisor, ErrorReopensAfterTheBackoff) {
  Supervised s;
  EXPECT_FALSE(s.poll(0ms));  // opens, does not grab in the same poll
  EXPECT_EQ(s.script->calls, (std::vector<std::string>{"open"}));
  EXPECT_TRUE(s.poll(10ms));
  EXPECT_TRUE(nv::isYuyvFrame(s.out));
  s.script->grabs = {errorStep("cam: read failed")};
  EXPECT_FALSE(s.poll(20ms));
  EXPECT_FALSE(s.supervisor.isOpen());
  EXPECT_EQ(s.script->calls.back(), "close");
  EXPECT_EQ(s.supervisor.nextOpenAt(), kT0 + 120ms);
  EXPECT_FALSE(s.poll(119ms));
  EXPECT_EQ(s.opens(), 1);
  EXPECT_FALSE(s.poll(120ms));
  EXPECT_EQ(s.opens(), 2);
  EXPECT_TRUE(s.supervisor.isOpen());
  EXPECT_TRUE(s.poll(130ms));

  EXPECT_EQ(s.kinds(), (Kinds{"opened", "error", "reopened"}));
  EXPECT_EQ(s.events[0].message, "scripted camera");
  EXPECT_EQ(s.events[1].message, "cam: read failed; reopening in 100 ms");
  EXPECT_EQ(s.events[1].at, kT0 + 20ms);
  const nv::CameraCounters& c = s.supervisor.counters();
  EXPECT_EQ(c.frames, 2u);
  EXPECT_EQ(c.opened, 1u);
  EXPECT_EQ(c.errors, 1u);
  EXPECT_EQ(c.reopened, 1u);
  EXPECT_EQ(c.openFailed + c.stalls + c.freezes, 0u);
}

TEST(CameraSupervisor, BackoffDoublesToItsMaximumAndStartsOverWhenHealthy) {
  Supervised s;
  for (int i = 0; i < 6; ++i) s.script->opens.push_back(nv::OpenResult::failure("cam: busy"));
  // Attempts at 0, then after 100, 200, 400, 800, 1600 and 2000 (the maximum) ms.
  const std::vector<int> attempts = {0, 100, 300, 700, 1500, 3100, 5100};
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    const auto t = std::chrono::milliseconds(attempts[i]);
    if (i > 0) {
      EXPECT_FALSE(s.poll(t - 1ms));
      EXPECT_EQ(s.opens(), static_cast<int>(i)) << "no open before the back-off has passed";
    }
    EXPECT_FALSE(s.poll(t));
    EXPECT_EQ(s.opens(), static_cast<int>(i) + 1);
  }
  EXPECT_TRUE(s.supervisor.isOpen());
  EXPECT_EQ(s.kinds(), (Kinds{"open_failed", "open_failed", "open_failed", "open_failed",
                              "open_failed", "open_failed", "opened"}));
  EXPECT_EQ(s.events[0].message, "cam: busy; next try in 100 ms");
  EXPECT_EQ(s.events[5].message, "cam: busy; next try in 2000 ms");
  EXPECT_EQ(s.supervisor.counters().openFailed, 6u);
  EXPECT_EQ(s.supervisor.backoff(), 2000ms);

  for (int i = 0; i < 29; ++i) ASSERT_TRUE(s.poll(5200ms + i * 33ms));
  EXPECT_EQ(s.supervisor.backoff(), 2000ms) << "not yet proven healthy";
  ASSERT_TRUE(s.poll(6200ms));
  EXPECT_EQ(s.supervisor.backoff(), 100ms);
}

TEST(CameraSupervisor, StallReopens) {
  Supervised s;
  s.poll(0ms);
  s.script->grabs = {noFrameStep(), noFrameStep(), noFrameStep()};
  EXPECT_FALSE(s.poll(500ms));
  EXPECT_FALSE(s.poll(999ms));
  EXPECT_TRUE(s.supervisor.isOpen());
  EXPECT_FALSE(s.poll(1000ms));  // 1 s since the open without a frame
  EXPECT_FALSE(s.supervisor.isOpen());
  EXPECT_EQ(s.events.back().message, "cam: no frame for 1000 ms; reopening in 100 ms");
  s.poll(1100ms);
  EXPECT_TRUE(s.supervisor.isOpen());
  EXPECT_TRUE(s.poll(1150ms));
  s.script->grabs = {noFrameStep(), noFrameStep()};
  EXPECT_FALSE(s.poll(2149ms));
  EXPECT_TRUE(s.supervisor.isOpen());
  EXPECT_FALSE(s.poll(2150ms));  // 1 s since the last frame
  EXPECT_FALSE(s.supervisor.isOpen());
  EXPECT_EQ(s.kinds(), (Kinds{"opened", "stalled", "reopened", "stalled"}));
  EXPECT_EQ(s.events.back().message, "cam: no frame for 1000 ms; reopening in 200 ms");
  EXPECT_EQ(s.supervisor.counters().stalls, 2u);
  EXPECT_EQ(s.supervisor.counters().noFrameYet, 5u);
}

TEST(CameraSupervisor, FrozenReopens) {
  Supervised s;
  s.poll(0ms);
  for (int i = 0; i < 30; ++i) s.script->grabs.push_back(frameStep(7));
  for (int i = 1; i <= 29; ++i) EXPECT_TRUE(s.poll(i * 33ms)) << i;
  EXPECT_FALSE(s.poll(30 * 33ms));  // the 30th identical frame
  EXPECT_FALSE(s.supervisor.isOpen());
  EXPECT_EQ(s.kinds(), (Kinds{"opened", "frozen"}));
  EXPECT_EQ(
      s.events.back().message,
      "cam: the same image for 30 frames (the driver repeats its buffer); reopening in 100 ms");
  s.poll(30 * 33ms + 100ms);
  EXPECT_TRUE(s.supervisor.isOpen());
  EXPECT_TRUE(s.poll(30 * 33ms + 110ms));  // distinct frames again
  EXPECT_EQ(s.supervisor.counters().freezes, 1u);
  EXPECT_EQ(s.supervisor.counters().frames, 30u);
}

TEST(CameraSupervisor, EventsInOrderAndCounters) {
  nv::SupervisorSettings settings;
  settings.health.frozenFrames = 3;
  Supervised s(settings);
  s.script->opens = {nv::OpenResult::failure("cam: busy"), nv::OpenResult::success("gain refused")};
  s.script->grabs = {frameStep(1), errorStep("cam: gone"), frameStep(2), noFrameStep(),
                     frameStep(5), frameStep(5),           frameStep(5), frameStep(6)};
  s.poll(0ms);     // open fails
  s.poll(100ms);   // opens (with a remark)
  s.poll(110ms);   // frame
  s.poll(120ms);   // error
  s.poll(320ms);   // reopens after 200 ms
  s.poll(330ms);   // frame
  s.poll(1330ms);  // nothing for 1 s: stalled
  s.poll(1730ms);  // reopens after 400 ms
  s.poll(1740ms);  // 5
  s.poll(1750ms);  // 5
  s.poll(1760ms);  // 5: frozen
  s.poll(2560ms);  // reopens after 800 ms
  EXPECT_TRUE(s.poll(2570ms));
  EXPECT_EQ(s.kinds(), (Kinds{"open_failed", "opened", "error", "reopened", "stalled", "reopened",
                              "frozen", "reopened"}));
  EXPECT_EQ(s.events[1].message, "scripted camera (gain refused)");
  const nv::CameraCounters& c = s.supervisor.counters();
  EXPECT_EQ(c.openFailed, 1u);
  EXPECT_EQ(c.opened, 1u);
  EXPECT_EQ(c.reopened, 3u);
  EXPECT_EQ(c.errors, 1u);
  EXPECT_EQ(c.stalls, 1u);
  EXPECT_EQ(c.freezes, 1u);
  EXPECT_EQ(c.noFrameYet, 1u);
  EXPECT_EQ(c.frames, 5u);  // 1, 2, 5, 5, 6
}

TEST(CameraSupervisor, WrongFrameShapeAndThrowingSourceAreErrors) {
  Supervised s;
  s.poll(0ms);
  Step bad = frameStep(1);
  bad.wrongShape = true;
  s.script->grabs = {bad};
  EXPECT_FALSE(s.poll(10ms));
  EXPECT_EQ(s.events.back().message,
            "cam gave a 320×240 frame of type CV_8UC2, not YUYV 640×480; reopening in 100 ms");
  s.poll(110ms);
  s.script->throwOnGrab = true;
  EXPECT_NO_THROW(s.poll(120ms));
  EXPECT_EQ(s.events.back().message, "cam: grab threw: scripted breakage; reopening in 200 ms");
  EXPECT_EQ(s.kinds(), (Kinds{"opened", "error", "reopened", "error"}));
}

TEST(CameraSupervisor, StillImageFreezesUnlessNoisy) {
  TempDir dir{"sources"};
  writeImage(dir / "still.png", testImage(4));
  for (const double noise : {0.0, 1.0}) {
    FakeClock clock;
    nv::ImageFileSettings files;
    files.path = dir / "still.png";
    files.noiseSigma = noise;
    std::vector<nv::CameraEvent> events;
    nv::CameraSupervisor supervisor(std::make_unique<nv::ImageFileSource>(files, clock.fn()), {},
                                    [&](const nv::CameraEvent& e) { events.push_back(e); });
    cv::Mat out;
    int frames = 0;
    for (int ms = 0; ms <= 2000; ms += 5) {  // 2 s polled every 5 ms: 30 fps paced by the source
      clock.now = kT0 + std::chrono::milliseconds(ms);
      frames += supervisor.poll(clock.now, out);
    }
    if (noise > 0.0) {
      EXPECT_EQ(events.size(), 1u);  // opened, nothing else
      EXPECT_NEAR(frames, 60, 1);
    } else {
      ASSERT_GE(events.size(), 2u);
      EXPECT_EQ(events[1].kind, nv::CameraEventKind::Frozen);
    }
  }
}

// --- capture settings ---------------------------------------------------------------------

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// camera.yaml with one substring of its `capture:` section replaced; the loader's error.
std::string captureError(const std::string& from, const std::string& to) {
  std::string text = readFile(kConfigDir / "camera.yaml");
  const auto section = text.find("\ncapture:");
  EXPECT_NE(section, std::string::npos);
  const auto pos = text.find(from, section);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos == std::string::npos) return "not found";
  text.replace(pos, from.size(), to);
  TempDir dir{"sources"};
  const fs::path file = dir / "camera.yaml";
  std::ofstream(file) << text;
  try {
    nv::loadCaptureSettings(file);
  } catch (const naokick::config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CaptureSettings, LoadsTheCaptureSection) {
  const nv::CaptureSettings s = nv::loadCaptureSettings(kConfigDir / "camera.yaml");
  EXPECT_EQ(s.device, "/dev/video-bottom");
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  EXPECT_DOUBLE_EQ(s.fps, 30.0);
  EXPECT_EQ(s.readTimeoutS, 1);
  EXPECT_EQ(s.stallTimeout, 1s);
  EXPECT_EQ(s.frozenFrames, 30);
  EXPECT_EQ(s.reopenBackoffInitial, 100ms);
  EXPECT_EQ(s.reopenBackoffMax, 2s);
  ASSERT_TRUE(s.controls.autoFocus.has_value());
  EXPECT_FALSE(*s.controls.autoFocus);
  EXPECT_FALSE(s.controls.exposure.has_value());
  EXPECT_FALSE(s.controls.autoExposure.has_value());

  const nv::SupervisorSettings sup = nv::supervisorSettings(s);
  EXPECT_EQ(sup.health.stallTimeout, 1s);
  EXPECT_EQ(sup.health.frozenFrames, 30);
  EXPECT_EQ(sup.reopenBackoffInitial, 100ms);
  EXPECT_EQ(sup.reopenBackoffMax, 2s);
}

TEST(CaptureSettings, OptionalControlsAreRead) {
  std::string text = readFile(kConfigDir / "camera.yaml");
  text += "\n";  // the controls map is the file's last one: append to it
  text += "    auto_exposure: 1\n    exposure: 120\n    auto_white_balance: no\n    gain: 16.5\n";
  TempDir dir{"sources"};
  std::ofstream(dir / "camera.yaml") << text;
  const nv::CaptureSettings s = nv::loadCaptureSettings(dir / "camera.yaml");
  EXPECT_EQ(s.controls.autoExposure.value_or(-1), 1);
  EXPECT_EQ(s.controls.exposure.value_or(-1.0), 120.0);
  EXPECT_EQ(s.controls.autoWhiteBalance.value_or(true), false);
  EXPECT_EQ(s.controls.gain.value_or(-1.0), 16.5);
}

TEST(CaptureSettings, ErrorsNameTheFileAndTheKey) {
  std::string e = captureError("frozen_frames: 30", "frozen_frames: 2.5");
  EXPECT_TRUE(contains(e, "camera.yaml: capture.frozen_frames: 2.5 is not a whole number")) << e;
  e = captureError("auto_focus: false", "auto_focus: maybe");
  EXPECT_TRUE(contains(e, "capture.controls.auto_focus: 'maybe' is not true or false")) << e;
  e = captureError("auto_focus: false", "autofocus: false");
  EXPECT_TRUE(contains(e, "capture.controls: unknown key 'autofocus'")) << e;
  e = captureError("width: 640", "width: 800");
  EXPECT_TRUE(contains(e, "capture.width: 800 is not 640")) << e;
  e = captureError("stall_timeout_s: 1.0", "stall_timeout_s: fast");
  EXPECT_TRUE(contains(e, "capture.stall_timeout_s: 'fast' is not a number")) << e;
  e = captureError("fps: 30", "fps: 0");
  EXPECT_TRUE(contains(e, "capture.fps: 0 is outside [1, 120]")) << e;
  e = captureError("reopen_backoff_max_s: 2.0", "reopen_backoff_max_s: 0.05");
  EXPECT_TRUE(contains(e, "capture.reopen_backoff_max_s: back-off max 0.05 s is below its initial"))
      << e;
  e = captureError("  device: /dev/video-bottom\n", "");
  EXPECT_TRUE(contains(e, "capture.device: missing")) << e;
  e = captureError("stall_timeout_s:", "stall_timeout:");
  EXPECT_TRUE(contains(e, "capture: unknown key 'stall_timeout'")) << e;
}

}  // namespace
