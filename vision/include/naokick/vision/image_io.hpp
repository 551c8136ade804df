#pragma once
// Image files read and written with libpng and libjpeg directly, plus binary PPM/PGM and
// uncompressed BMP by hand: what OpenCV's imgcodecs did here, without its dependency tree
// (GDAL, OpenEXR, GDCM, TIFF, … ≈ 140 libraries, ≈ 180 MB in the robot's bundle).
//
// Reading mirrors cv::imread(path, cv::IMREAD_COLOR): 8-bit BGR whatever the file holds (grey
// and palettes expanded, alpha dropped, 16-bit samples cut to their high byte); the kind is
// told by the file's first bytes, not its name.

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace naokick::vision {

struct ImageRead {
  cv::Mat bgr;        // CV_8UC3; empty on failure
  std::string error;  // why the file could not be read; empty on success
  bool ok() const { return error.empty(); }
};

/// PNG (any bit depth and colour type), JPEG (baseline and progressive; grey or YCbCr), PPM and
/// PGM (P2, P3, P5, P6; maxval ≤ 65535) and BMP (uncompressed, 8, 24 or 32 bits a pixel).
/// Never throws: a missing, truncated or unsupported file is an `error` such as "not a PNG,
/// JPEG, PPM/PGM or BMP file" or "a 16-bit BMP is not read (8, 24 or 32 bits only)".
ImageRead readImage(const std::filesystem::path& path);

/// Writes an 8-bit BGR (CV_8UC3) or grey (CV_8UC1) image, the kind by the extension (any case):
/// .png (lossless), .jpg / .jpeg (quality 95), .ppm (binary P6), .bmp (24-bit). Returns "" or
/// why it could not ("unknown image extension '.tif' (png, jpg, jpeg, ppm, bmp)",
/// "cannot open … for writing: …"); never throws.
std::string writeImage(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace naokick::vision
