#pragma once
// Ground point ↔ pixel through the camera model. Pure functions, no allocation except where
// OpenCV's undistortion is used (pixelToGroundUndistorted).

#include <Eigen/Core>
#include <optional>

#include "naokick/vision/camera_model.hpp"

namespace naokick::vision {

/// A pixel in OpenCV's convention: u = column, v = row (px).
struct Pixel {
  double u = 0.0;
  double v = 0.0;
};

/// A point in the paper's image frame {I}: origin at the middle of the image's bottom edge,
/// x up, y left (px).
struct ImagePoint {
  double x = 0.0;
  double y = 0.0;
};

/// {I} from a pixel: x_I = height − v, y_I = width/2 − u (480 − v, 320 − u at 640×480).
ImagePoint pixelToImageFrame(const Pixel& p, int width = 640, int height = 480);
/// The inverse of pixelToImageFrame.
Pixel imageFrameToPixel(const ImagePoint& p, int width = 640, int height = 480);

/// Normalised OpenCV image coordinates (x/z, y/z) through the distortion model, same math as
/// cv::projectPoints.
Eigen::Vector2d distortNormalized(const Distortion& d, const Eigen::Vector2d& xy);

/// A point in OpenCV's camera frame to a pixel through the distorted camera; nullopt if the
/// point is not in front of the camera.
std::optional<Pixel> projectOpenCvPoint(const CameraCalibration& cal, const Eigen::Vector3d& pCv);

/// A point in {R} (m) to a pixel through the distorted camera (nullopt if behind the camera).
/// The pixel may lie outside the image. Allocation-free.
std::optional<Pixel> projectToPixel(const CameraView& view, const Eigen::Vector3d& pointInRobot);

/// The pixel's viewing ray through the plain pinhole (distortion ignored), intersected with the
/// plane z = heightM of {R} (z = ball radius for a ball centre, z = 0 for a post base).
/// nullopt if the ray does not meet the plane in front of the camera. Allocation-free.
std::optional<Eigen::Vector3d> pixelToGroundPinhole(const CameraView& view, const Pixel& px,
                                                    double heightM);

/// As pixelToGroundPinhole, but the pixel is first undistorted with the view's distortion
/// coefficients (cv::undistortPoints, iterated to convergence).
std::optional<Eigen::Vector3d> pixelToGroundUndistorted(const CameraView& view, const Pixel& px,
                                                        double heightM);

/// The undistorted normalised coordinates (x/z, y/z in OpenCV's frame) of a distorted pixel.
Eigen::Vector2d undistortPixel(const CameraCalibration& cal, const Pixel& px);

}  // namespace naokick::vision
