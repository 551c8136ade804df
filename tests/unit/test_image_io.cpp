// naokick::image_io against OpenCV's imgcodecs, which the tests still link: every kind of file
// cv::imwrite makes is read by readImage as cv::imread(IMREAD_COLOR) reads it, and what
// writeImage makes cv::imread reads back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "naokick/vision/image_io.hpp"
#include "temp_dir.hpp"

namespace nv = naokick::vision;
namespace fs = std::filesystem;

namespace {

using naokick::test::TempDir;

cv::Mat noise(int rows, int cols, int type, int seed) {
  cv::Mat m(rows, cols, type);
  cv::RNG(static_cast<std::uint64_t>(seed))
      .fill(m, cv::RNG::UNIFORM, 0, m.depth() == CV_16U ? 65536 : 256);
  return m;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

/// Writes `image` with OpenCV, reads it with both, and expects the same 8-bit BGR pixels.
void expectReadAsOpenCvReads(const fs::path& file, const cv::Mat& image,
                             const std::vector<int>& params = {}) {
  ASSERT_TRUE(cv::imwrite(file.string(), image, params)) << file;
  const cv::Mat expected = cv::imread(file.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(expected.empty()) << file;
  const nv::ImageRead got = nv::readImage(file);
  ASSERT_TRUE(got.ok()) << file << ": " << got.error;
  EXPECT_TRUE(sameBytes(got.bgr, expected)) << file;
}

TEST(ImageIo, ReadsWhatOpenCvWritesAsOpenCvReadsIt) {
  TempDir dir{"image_io"};
  const cv::Mat bgr = noise(37, 53, CV_8UC3, 1);  // odd sizes: row padding in BMP
  expectReadAsOpenCvReads(dir / "a.png", bgr);
  expectReadAsOpenCvReads(dir / "b.bmp", bgr);
  expectReadAsOpenCvReads(dir / "c.ppm", bgr);
  expectReadAsOpenCvReads(dir / "d.jpg", bgr);
  expectReadAsOpenCvReads(dir / "e.jpg", bgr, {cv::IMWRITE_JPEG_PROGRESSIVE, 1});
  expectReadAsOpenCvReads(dir / "f.ppm", bgr, {cv::IMWRITE_PXM_BINARY, 0});  // P3, ASCII
  expectReadAsOpenCvReads(dir / "interlaced.png", bgr);

  const cv::Mat grey = noise(37, 53, CV_8UC1, 2);
  expectReadAsOpenCvReads(dir / "grey.png", grey);
  expectReadAsOpenCvReads(dir / "grey.pgm", grey);
  expectReadAsOpenCvReads(dir / "grey.bmp", grey);  // OpenCV: 8 bits with a grey palette
  expectReadAsOpenCvReads(dir / "grey.jpg", grey);
  expectReadAsOpenCvReads(dir / "grey-ascii.pgm", grey, {cv::IMWRITE_PXM_BINARY, 0});

  expectReadAsOpenCvReads(dir / "deep.png", noise(37, 53, CV_16UC3, 3));  // high byte
  expectReadAsOpenCvReads(dir / "deep-grey.png", noise(37, 53, CV_16UC1, 4));
  expectReadAsOpenCvReads(dir / "alpha.png", noise(37, 53, CV_8UC4, 5));  // alpha dropped
  expectReadAsOpenCvReads(dir / "bits.png", noise(37, 53, CV_8UC1, 6) > 128,
                          {cv::IMWRITE_PNG_BILEVEL, 1});
}

TEST(ImageIo, TheKindIsToldByTheContentNotTheName) {
  TempDir dir{"image_io"};
  const cv::Mat bgr = noise(8, 8, CV_8UC3, 7);
  ASSERT_TRUE(cv::imwrite((dir / "a.png").string(), bgr));
  fs::rename(dir / "a.png", dir / "a.jpg");
  const nv::ImageRead got = nv::readImage(dir / "a.jpg");
  ASSERT_TRUE(got.ok()) << got.error;
  EXPECT_TRUE(sameBytes(got.bgr, bgr));
}

TEST(ImageIo, WritesWhatOpenCvReads) {
  TempDir dir{"image_io"};
  const cv::Mat bgr = noise(37, 53, CV_8UC3, 8);
  for (const char* name : {"a.png", "b.PNG", "c.bmp", "d.ppm"}) {
    ASSERT_EQ(nv::writeImage(dir / name, bgr), "") << name;
    EXPECT_TRUE(sameBytes(cv::imread((dir / name).string(), cv::IMREAD_COLOR), bgr)) << name;
  }
  const cv::Mat grey = noise(37, 53, CV_8UC1, 9);
  ASSERT_EQ(nv::writeImage(dir / "grey.png", grey), "");
  EXPECT_TRUE(sameBytes(cv::imread((dir / "grey.png").string(), cv::IMREAD_GRAYSCALE), grey));

  const cv::Mat flat(48, 64, CV_8UC3, cv::Scalar(40, 120, 200));
  ASSERT_EQ(nv::writeImage(dir / "flat.jpeg", flat), "");
  const cv::Mat jpeg = cv::imread((dir / "flat.jpeg").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(jpeg.empty());
  EXPECT_LE(cv::norm(jpeg, flat, cv::NORM_INF), 3.0);  // quality 95 of a flat colour
}

TEST(ImageIo, ErrorsSayWhy) {
  TempDir dir{"image_io"};
  const cv::Mat bgr = noise(8, 8, CV_8UC3, 10);
  EXPECT_EQ(nv::writeImage(dir / "a.tif", bgr),
            "unknown image extension '.tif' (png, jpg, jpeg, ppm, bmp)");
  EXPECT_EQ(nv::writeImage(dir / "a.png", cv::Mat()), "an empty image");
  EXPECT_EQ(nv::writeImage(dir / "a.png", cv::Mat(4, 4, CV_32FC1)),
            "a CV_32FC1 image (8-bit BGR or grey only)");
  EXPECT_NE(nv::writeImage(dir / "no-such-dir" / "a.ppm", bgr).find("cannot open"),
            std::string::npos);

  std::ofstream(dir / "text.png") << "this is not a PNG";
  nv::ImageRead r = nv::readImage(dir / "text.png");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.bgr.empty());
  EXPECT_EQ(r.error, "not a PNG, JPEG, PPM/PGM or BMP file");

  r = nv::readImage(dir / "missing.png");
  EXPECT_EQ(r.error,
            "cannot open " + (dir / "missing.png").string() + ": No such file or directory");

  ASSERT_TRUE(cv::imwrite((dir / "whole.png").string(), noise(64, 64, CV_8UC3, 11)));
  fs::resize_file(dir / "whole.png", 200);  // cut in the middle of the image data
  r = nv::readImage(dir / "whole.png");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.bgr.empty());

  ASSERT_EQ(nv::writeImage(dir / "whole.bmp", bgr), "");
  fs::resize_file(dir / "whole.bmp", 100);
  EXPECT_EQ(nv::readImage(dir / "whole.bmp").error, "a truncated BMP file");

  std::ofstream(dir / "short.ppm") << "P6\n4 4\n255\nabc";
  EXPECT_EQ(nv::readImage(dir / "short.ppm").error, "a truncated PPM/PGM file");
}

TEST(ImageIo, PnmMaxvalIsScaledAndCommentsSkipped) {
  TempDir dir{"image_io"};
  std::ofstream(dir / "small.pgm") << "P2\n# a comment\n2 1\n# another\n15\n0 15\n";
  const nv::ImageRead r = nv::readImage(dir / "small.pgm");
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.bgr.size(), cv::Size(2, 1));
  EXPECT_EQ(r.bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(r.bgr.at<cv::Vec3b>(0, 1), cv::Vec3b(255, 255, 255));
}

}  // namespace
