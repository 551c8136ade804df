#include "naokick/vision/image_file_source.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <system_error>
#include <utility>

#include "naokick/vision/image_io.hpp"
#include "naokick/vision/yuyv.hpp"

namespace naokick::vision {

namespace fs = std::filesystem;

namespace {

constexpr const char* kImageKinds = "png, jpg, jpeg, ppm, bmp";

}  // namespace

bool isImageFile(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".ppm" || ext == ".bmp";
}

ImageFileSource::ImageFileSource(ImageFileSettings settings, Now now)
    : settings_(std::move(settings)), now_(std::move(now)), name_(settings_.path.string()) {
  if (settings_.fps > 0.0) {
    period_ = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / settings_.fps));
  }
}

OpenResult ImageFileSource::open() {
  close();
  const fs::path& p = settings_.path;
  std::error_code ec;
  const fs::file_status status = fs::status(p, ec);
  if (!fs::exists(status)) {
    return OpenResult::failure(
        fmt::format("{}: {}", isImageFile(p) ? "no such image file" : "no such directory", name_));
  }
  std::vector<fs::path> files;
  if (fs::is_directory(status)) {
    try {
      for (const fs::directory_entry& e : fs::directory_iterator(p)) {
        if (e.is_regular_file() && isImageFile(e.path())) files.push_back(e.path());
      }
    } catch (const fs::filesystem_error& e) {
      return OpenResult::failure(fmt::format("cannot list directory {}: {}", name_, e.what()));
    }
    if (files.empty()) {
      return OpenResult::failure(
          fmt::format("no images ({}) in directory: {}", kImageKinds, name_));
    }
    std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
      return a.filename().string() < b.filename().string();
    });
  } else if (fs::is_regular_file(status) && isImageFile(p)) {
    files.push_back(p);
  } else {
    return OpenResult::failure(fmt::format("{} is not an image file ({})", name_, kImageKinds));
  }
  files_ = std::move(files);
  next_ = 0;
  started_ = false;
  open_ = true;
  return OpenResult::success();
}

void ImageFileSource::close() { open_ = false; }

GrabResult ImageFileSource::grab(cv::Mat& yuyv) {
  if (!open_) return GrabResult::error(fmt::format("{} is not open", name_));
  if (next_ >= files_.size()) return GrabResult::noFrameYet();  // the end, loop off
  const Clock::time_point now = now_();
  if (period_ > Clock::duration::zero() && started_ && now < due_) return GrabResult::noFrameYet();

  const fs::path& file = files_[next_];
  if (++next_ >= files_.size() && settings_.loop) next_ = 0;
  const ImageRead image = readImage(file);
  if (!image.ok()) {
    return GrabResult::error(fmt::format("unreadable image: {} ({})", file.string(), image.error));
  }
  const cv::Mat& bgr = image.bgr;
  if (bgr.cols != kFrameWidth || bgr.rows != kFrameHeight) {
    return GrabResult::error(fmt::format("{} is {}×{}, not {}×{}", file.string(), bgr.cols,
                                         bgr.rows, kFrameWidth, kFrameHeight));
  }
  bgrToYuyv(bgr, settings_.noiseSigma, ++frames_).copyTo(yuyv);

  // On the grid of 1/fps steps from the first image; a consumer a whole period late restarts it.
  if (!started_ || now - due_ >= period_) {
    due_ = now + period_;
  } else {
    due_ += period_;
  }
  started_ = true;
  return GrabResult::frame();
}

std::string ImageFileSource::describe() const {
  std::string text = fmt::format("images {}: ", name_);
  text += settings_.fps > 0.0 ? fmt::format("{:.1f} fps", settings_.fps) : "unpaced";
  text += settings_.loop ? ", looping" : ", once";
  if (settings_.noiseSigma > 0.0) text += fmt::format(", noise σ {}", settings_.noiseSigma);
  if (open_) {
    text += fmt::format(", {} image(s), next {}", files_.size(),
                        next_ < files_.size() ? files_[next_].filename().string() : "(end)");
  }
  return text;
}

}  // namespace naokick::vision
