#include "naokick/vision/ball_detector.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace naokick::vision {

BallDetector::BallDetector(const BallDetectorParams& params, const CameraCalibration& calibration)
    : params_(params), calibration_(calibration) {}

cv::Mat BallDetector::redMask(const cv::Mat& yuyv) const {
  CV_Assert(yuyv.type() == CV_8UC2);
  cv::Mat bgr, hsv, low, high;
  cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(0, params_.saturationMin, params_.valueMin),
              cv::Scalar(params_.hueLowMax, 255, 255), low);
  cv::inRange(hsv, cv::Scalar(params_.hueHighMin, params_.saturationMin, params_.valueMin),
              cv::Scalar(180, 255, 255), high);
  cv::Mat mask = low | high;
  // Remove isolated noise pixels, close pinholes.
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  return mask;
}

BallDetection BallDetector::detect(const cv::Mat& yuyv) const {
  BallDetection det;
  const cv::Mat mask = redMask(yuyv);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  int best = -1;
  double bestArea = 0.0;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const double a = cv::contourArea(contours[i]);
    if (a > bestArea) {
      bestArea = a;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return det;
  const std::vector<cv::Point>& contour = contours[static_cast<std::size_t>(best)];
  const cv::Rect box = cv::boundingRect(contour);
  const int pixelArea = cv::countNonZero(mask(box));
  if (pixelArea < params_.minAreaPx) return det;
  cv::Point2f enclosingCentre;
  float enclosingRadius = 0.0f;
  cv::minEnclosingCircle(contour, enclosingCentre, enclosingRadius);
  const double perimeter = cv::arcLength(contour, true);
  det.areaPx = pixelArea;
  det.radiusPx = enclosingRadius;
  det.touchesBorder =
      box.x <= 0 || box.y <= 0 || box.x + box.width >= mask.cols || box.y + box.height >= mask.rows;
  // The contour runs through boundary pixel centres: the blob reaches half a pixel further.
  const double r = enclosingRadius + 0.5;
  det.fillRatio = pixelArea / (std::numbers::pi * r * r);
  // 4πA/P², with the contour (through boundary pixel centres) widened by half a pixel.
  det.circularity = 4.0 * std::numbers::pi * pixelArea /
                    ((perimeter + std::numbers::pi) * (perimeter + std::numbers::pi));
  if (!det.touchesBorder &&
      (det.fillRatio < params_.minFillRatio || det.circularity < params_.minCircularity))
    return det;

  // The centre: fit a circular cone of undistorted viewing rays to the contour points that are
  // not on the image border: unit rays r_i with r_i · w = 1 (w = axis / cos α), least squares.
  std::vector<cv::Point2d> pts;
  pts.reserve(contour.size());
  for (const cv::Point& p : contour)
    if (p.x > 0 && p.y > 0 && p.x < mask.cols - 1 && p.y < mask.rows - 1)
      pts.emplace_back(p.x, p.y);
  const cv::Moments m = cv::moments(mask(box), true);
  det.centre = {box.x + m.m10 / m.m00, box.y + m.m01 / m.m00};
  if (pts.size() >= 8) {
    const Intrinsics& k = calibration_.intrinsics;
    const Distortion& d = calibration_.distortion;
    const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    const cv::Matx<double, 1, 5> coeffs(d.k1, d.k2, d.p1, d.p2, d.k3);
    std::vector<cv::Point2d> undist;
    cv::undistortPoints(
        pts, undist, camera, coeffs, cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-10));
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atb = Eigen::Vector3d::Zero();
    for (const cv::Point2d& q : undist) {
      const Eigen::Vector3d ray = Eigen::Vector3d(q.x, q.y, 1.0).normalized();
      ata += ray * ray.transpose();
      atb += ray;
    }
    const Eigen::Vector3d w = ata.ldlt().solve(atb);
    if (w.allFinite() && w.z() > 0.0) {
      if (const std::optional<Pixel> c = projectOpenCvPoint(calibration_, w.normalized()))
        det.centre = *c;
    }
  }
  det.found = true;
  return det;
}

}  // namespace naokick::vision
