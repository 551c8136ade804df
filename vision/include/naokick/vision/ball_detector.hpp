#pragma once
// A red-ball detector on a YUYV 4:2:2 frame: HSV colour segmentation, the largest blob, a shape
// check, and a sub-pixel centre. "No ball" is an answer (found = false), not an error.
// Not real-time safe (OpenCV allocates); meant for the vision thread at 30 fps.

#include <opencv2/core.hpp>

#include "naokick/vision/camera_model.hpp"
#include "naokick/vision/projection.hpp"

namespace naokick::vision {

struct BallDetection {
  bool found = false;
  /// The pixel of the ball centre (its projection through the distorted camera), px.
  Pixel centre;
  double radiusPx = 0.0;  // of the blob's minimum enclosing circle
  int areaPx = 0;
  bool touchesBorder = false;
  double fillRatio = 0.0;
  double circularity = 0.0;
};

class BallDetector {
 public:
  /// The calibration is used for the centre: the contour is undistorted and a circular cone of
  /// viewing rays fitted to it (a sphere's silhouette), whose axis is the direction to the ball
  /// centre; that direction is projected back through the distortion. This removes the
  /// perspective and lens bias of the blob's centroid (up to a few px near the image edges).
  BallDetector(const BallDetectorParams& params, const CameraCalibration& calibration);

  /// The ball in a CV_8UC2 YUYV frame (Y0 U Y1 V).
  BallDetection detect(const cv::Mat& yuyv) const;
  /// The red mask (CV_8UC1, 255 = red) the detector segments, for tools.
  cv::Mat redMask(const cv::Mat& yuyv) const;

 private:
  BallDetectorParams params_;
  CameraCalibration calibration_;
};

}  // namespace naokick::vision
