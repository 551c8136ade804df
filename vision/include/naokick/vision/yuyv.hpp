#pragma once
// The camera's pixel format: YUYV 4:2:2, as the NAO's cameras deliver it.

#include <cstdint>
#include <opencv2/core/mat.hpp>

namespace naokick::vision {

/// BGR (CV_8UC3, even width) to YUYV 4:2:2 (CV_8UC2), BT.601 limited range as OpenCV's
/// COLOR_YUV2BGR_YUYV expects; chroma is the mean of each pixel pair. Gaussian noise of
/// `noiseSigma` levels on every byte if > 0.
cv::Mat bgrToYuyv(const cv::Mat& bgr, double noiseSigma = 0.0, std::uint64_t seed = 1);

}  // namespace naokick::vision
