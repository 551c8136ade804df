#include "naokick/vision/projection.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace naokick::vision {

ImagePoint pixelToImageFrame(const Pixel& p, int width, int height) {
  return {static_cast<double>(height) - p.v, static_cast<double>(width) / 2.0 - p.u};
}

Pixel imageFrameToPixel(const ImagePoint& p, int width, int height) {
  return {static_cast<double>(width) / 2.0 - p.y, static_cast<double>(height) - p.x};
}

Eigen::Vector2d distortNormalized(const Distortion& d, const Eigen::Vector2d& xy) {
  const double x = xy.x();
  const double y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  return {x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x),
          y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y};
}

std::optional<Pixel> projectOpenCvPoint(const CameraCalibration& cal, const Eigen::Vector3d& p) {
  if (p.z() <= 1e-9) return std::nullopt;
  const Eigen::Vector2d xd = distortNormalized(cal.distortion, {p.x() / p.z(), p.y() / p.z()});
  const Intrinsics& k = cal.intrinsics;
  return Pixel{k.fx * xd.x() + k.cx, k.fy * xd.y() + k.cy};
}

std::optional<Pixel> projectToPixel(const CameraView& view, const Eigen::Vector3d& pointInRobot) {
  return projectOpenCvPoint(view.calibration,
                            cameraToOpenCv(view.cameraInRobot.inverse() * pointInRobot));
}

namespace {

std::optional<Eigen::Vector3d> intersect(const CameraView& view, const Eigen::Vector2d& xn,
                                         double heightM) {
  const Eigen::Vector3d dir =
      view.cameraInRobot.linear() * openCvToCamera(Eigen::Vector3d(xn.x(), xn.y(), 1.0));
  const Eigen::Vector3d origin = view.cameraInRobot.translation();
  if (dir.z() >= -1e-12) return std::nullopt;
  const double t = (heightM - origin.z()) / dir.z();
  if (t <= 0.0) return std::nullopt;
  return origin + t * dir;
}

}  // namespace

std::optional<Eigen::Vector3d> pixelToGroundPinhole(const CameraView& view, const Pixel& px,
                                                    double heightM) {
  const Intrinsics& k = view.calibration.intrinsics;
  return intersect(view, {(px.u - k.cx) / k.fx, (px.v - k.cy) / k.fy}, heightM);
}

Eigen::Vector2d undistortPixel(const CameraCalibration& cal, const Pixel& px) {
  const Intrinsics& k = cal.intrinsics;
  const Distortion& d = cal.distortion;
  if (d.isZero()) return {(px.u - k.cx) / k.fx, (px.v - k.cy) / k.fy};
  const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Matx<double, 1, 5> coeffs(d.k1, d.k2, d.p1, d.p2, d.k3);
  cv::Vec2d src(px.u, px.v);
  cv::Vec2d dst;
  cv::Mat srcMat(1, 1, CV_64FC2, src.val);
  cv::Mat dstMat(1, 1, CV_64FC2, dst.val);
  cv::undistortPoints(
      srcMat, dstMat, camera, coeffs, cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  return {dst[0], dst[1]};
}

std::optional<Eigen::Vector3d> pixelToGroundUndistorted(const CameraView& view, const Pixel& px,
                                                        double heightM) {
  return intersect(view, undistortPixel(view.calibration, px), heightM);
}

}  // namespace naokick::vision
