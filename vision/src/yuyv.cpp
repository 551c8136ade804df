#include "naokick/vision/yuyv.hpp"

#include <opencv2/core.hpp>

namespace naokick::vision {

cv::Mat bgrToYuyv(const cv::Mat& bgr, double noiseSigma, std::uint64_t seed) {
  CV_Assert(bgr.type() == CV_8UC3 && bgr.cols % 2 == 0);
  cv::Mat yuyv(bgr.rows, bgr.cols, CV_8UC2);
  cv::Mat noise;
  if (noiseSigma > 0.0) {
    noise.create(bgr.rows, bgr.cols, CV_32FC2);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noiseSigma);
  }
  auto sat = [](double v) { return cv::saturate_cast<std::uint8_t>(v); };
  for (int row = 0; row < bgr.rows; ++row) {
    const cv::Vec3b* in = bgr.ptr<cv::Vec3b>(row);
    cv::Vec2b* out = yuyv.ptr<cv::Vec2b>(row);
    const cv::Vec2f* n = noiseSigma > 0.0 ? noise.ptr<cv::Vec2f>(row) : nullptr;
    for (int col = 0; col < bgr.cols; col += 2) {
      double y[2], u = 0.0, v = 0.0;
      for (int k = 0; k < 2; ++k) {
        const double b = in[col + k][0], g = in[col + k][1], r = in[col + k][2];
        y[k] = 16.0 + 0.256788 * r + 0.504129 * g + 0.097906 * b;
        u += 128.0 - 0.148223 * r - 0.290993 * g + 0.439216 * b;
        v += 128.0 + 0.439216 * r - 0.367788 * g - 0.071427 * b;
      }
      u /= 2.0;
      v /= 2.0;
      if (n) {
        y[0] += n[col][0];
        u += n[col][1];
        y[1] += n[col + 1][0];
        v += n[col + 1][1];
      }
      out[col] = cv::Vec2b(sat(y[0]), sat(u));
      out[col + 1] = cv::Vec2b(sat(y[1]), sat(v));
    }
  }
  return yuyv;
}

}  // namespace naokick::vision
