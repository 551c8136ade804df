#include "naokick/vision/image_io.hpp"

#include <fmt/format.h>
#include <jpeglib.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <vector>

namespace naokick::vision {

namespace fs = std::filesystem;

namespace {

using Bytes = std::vector<std::uint8_t>;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// --- PNG ---------------------------------------------------------------------------------------
// libpng reports errors by longjmp: the functions that may be jumped out of hold only trivially
// destructible locals, and what they fill lives in the caller.

void pngError(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

bool decodePng(std::FILE* file, cv::Mat* out, std::string* error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, error, pngError, pngWarning);
  if (png == nullptr) return *error = "out of memory", false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return *error = "out of memory", false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  // As cv::imread(IMREAD_COLOR): palette and low-depth grey expanded (tRNS to alpha, then
  // dropped), 16 bits cut to the high byte, grey to three channels, BGR order.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_set_bgr(png);
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  if (png_get_channels(png, info) != 3 || png_get_bit_depth(png, info) != 8 ||
      png_get_rowbytes(png, info) != std::size_t{width} * 3) {
    png_destroy_read_struct(&png, &info, nullptr);
    return *error = "a PNG layout libpng did not turn into 8-bit BGR", false;
  }
  out->create(static_cast<int>(height), static_cast<int>(width), CV_8UC3);
  for (int pass = 0; pass < passes; ++pass) {
    for (png_uint_32 y = 0; y < height; ++y)
      png_read_row(png, out->ptr(static_cast<int>(y)), nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

std::string encodePng(const fs::path& path, const cv::Mat& image) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.cols);
  png.height = static_cast<png_uint_32>(image.rows);
  png.format = image.channels() == 3 ? PNG_FORMAT_BGR : PNG_FORMAT_GRAY;
  const auto stride = static_cast<png_int_32>(image.step[0]);
  if (png_image_write_to_file(&png, path.c_str(), 0, image.data, stride, nullptr) == 0) {
    return fmt::format("libpng: {}", png.message);
  }
  return {};
}

// --- JPEG --------------------------------------------------------------------------------------

struct JpegError {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpegErrorExit(j_common_ptr info) {
  auto* e = reinterpret_cast<JpegError*>(info->err);
  info->err->format_message(info, e->message);
  std::longjmp(e->jump, 1);
}
void jpegQuiet(j_common_ptr) {}  // warnings (a truncated file is filled grey, as OpenCV does)

bool decodeJpeg(std::FILE* file, cv::Mat* out, std::string* error) {
  jpeg_decompress_struct info{};
  JpegError e{};
  info.err = jpeg_std_error(&e.manager);
  e.manager.error_exit = jpegErrorExit;
  e.manager.output_message = jpegQuiet;
  if (setjmp(e.jump)) {
    *error = fmt::format("libjpeg: {}", e.message);
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, file);
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_EXT_BGR;  // from grey, YCbCr or RGB; CMYK is refused by libjpeg
  jpeg_start_decompress(&info);
  out->create(static_cast<int>(info.output_height), static_cast<int>(info.output_width), CV_8UC3);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = out->ptr(static_cast<int>(info.output_scanline));
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

bool encodeJpegInto(std::FILE* file, const cv::Mat* image, std::string* error) {
  jpeg_compress_struct info{};
  JpegError e{};
  info.err = jpeg_std_error(&e.manager);
  e.manager.error_exit = jpegErrorExit;
  e.manager.output_message = jpegQuiet;
  if (setjmp(e.jump)) {
    *error = fmt::format("libjpeg: {}", e.message);
    jpeg_destroy_compress(&info);
    return false;
  }
  jpeg_create_compress(&info);
  jpeg_stdio_dest(&info, file);
  info.image_width = static_cast<JDIMENSION>(image->cols);
  info.image_height = static_cast<JDIMENSION>(image->rows);
  info.input_components = image->channels();
  info.in_color_space = image->channels() == 3 ? JCS_EXT_BGR : JCS_GRAYSCALE;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, 95, TRUE);  // cv::imwrite's default
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(image->ptr(static_cast<int>(info.next_scanline)));
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  return true;
}

// --- PPM / PGM ---------------------------------------------------------------------------------

/// The next header number of a PNM file at `at` (whitespace and # comments skipped).
std::optional<unsigned> pnmNumber(const Bytes& b, std::size_t& at) {
  while (at < b.size()) {
    if (b[at] == '#') {
      while (at < b.size() && b[at] != '\n' && b[at] != '\r') ++at;
    } else if (std::isspace(b[at])) {
      ++at;
    } else {
      break;
    }
  }
  if (at >= b.size() || !std::isdigit(b[at])) return std::nullopt;
  std::uint64_t v = 0;
  while (at < b.size() && std::isdigit(b[at])) {
    v = v * 10 + (b[at++] - '0');
    if (v > 1u << 30) return std::nullopt;
  }
  return static_cast<unsigned>(v);
}

std::string decodePnm(const Bytes& b, cv::Mat& out) {
  const char kind = static_cast<char>(b[1]);
  const bool ascii = kind == '2' || kind == '3';
  const int channels = (kind == '3' || kind == '6') ? 3 : 1;
  std::size_t at = 2;
  const auto width = pnmNumber(b, at);
  const auto height = pnmNumber(b, at);
  const auto maxval = pnmNumber(b, at);
  if (!width || !height || !maxval || *width == 0 || *height == 0 || *maxval == 0 ||
      *maxval > 65535) {
    return "a PPM/PGM header without width, height and maxval 1…65535";
  }
  ++at;  // the one whitespace character after maxval
  const std::size_t samples = std::size_t{*width} * *height * channels;
  const std::size_t bytesPerSample = *maxval > 255 ? 2 : 1;
  if (!ascii && b.size() < at + samples * bytesPerSample) return "a truncated PPM/PGM file";
  out.create(static_cast<int>(*height), static_cast<int>(*width), CV_8UC3);
  std::uint8_t* dst = out.data;  // freshly created: continuous
  for (std::size_t i = 0; i < samples; ++i) {
    unsigned v = 0;
    if (ascii) {
      const auto n = pnmNumber(b, at);
      if (!n) return "a truncated PPM/PGM file";
      v = *n;
    } else if (bytesPerSample == 2) {
      v = (unsigned{b[at + 2 * i]} << 8) | b[at + 2 * i + 1];
    } else {
      v = b[at + i];
    }
    const auto s = static_cast<std::uint8_t>((std::min(v, *maxval) * 255u + *maxval / 2) / *maxval);
    if (channels == 1) {
      dst[3 * i] = dst[3 * i + 1] = dst[3 * i + 2] = s;
    } else {
      dst[i - i % 3 + 2 - i % 3] = s;  // RGB in the file, BGR in the matrix
    }
  }
  return {};
}

// --- BMP ---------------------------------------------------------------------------------------

std::uint32_t le32(const Bytes& b, std::size_t at) {
  return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (std::uint32_t{b[at + 3]} << 24);
}
std::uint16_t le16(const Bytes& b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}

std::string decodeBmp(const Bytes& b, cv::Mat& out) {
  if (b.size() < 26) return "a truncated BMP file";
  const std::uint32_t offset = le32(b, 10);
  const std::uint32_t headerSize = le32(b, 14);
  const bool core = headerSize == 12;  // OS/2 BITMAPCOREHEADER
  if (!core && headerSize < 40) return fmt::format("a BMP header of {} bytes", headerSize);
  if (b.size() < 14 + std::size_t{headerSize}) return "a truncated BMP file";
  const std::int64_t width = core ? le16(b, 18) : static_cast<std::int32_t>(le32(b, 18));
  const std::int64_t rawHeight = core ? le16(b, 20) : static_cast<std::int32_t>(le32(b, 22));
  const unsigned bits = core ? le16(b, 24) : le16(b, 28);
  const std::uint32_t compression = core ? 0 : le32(b, 30);
  if (compression != 0) return "a compressed BMP is not read (uncompressed only)";
  if (bits != 1 && bits != 4 && bits != 8 && bits != 24 && bits != 32) {
    return fmt::format("a {}-bit BMP is not read (1, 4, 8, 24 or 32 bits only)", bits);
  }
  const bool bottomUp = rawHeight > 0;
  const std::int64_t height = bottomUp ? rawHeight : -rawHeight;
  if (width <= 0 || height <= 0 || width > 1 << 16 || height > 1 << 16) {
    return fmt::format("a BMP of {}×{} pixels", width, rawHeight);
  }
  std::vector<cv::Vec3b> palette;
  if (bits <= 8) {
    const std::size_t entry = core ? 3 : 4;
    std::size_t count = core ? 0 : le32(b, 46);
    if (count == 0 || count > (1u << bits)) count = std::size_t{1} << bits;
    const std::size_t at = 14 + headerSize;
    if (b.size() < at + count * entry) return "a truncated BMP palette";
    for (std::size_t i = 0; i < count; ++i) {
      palette.emplace_back(b[at + i * entry], b[at + i * entry + 1], b[at + i * entry + 2]);
    }
  }
  const std::size_t stride = ((static_cast<std::size_t>(width) * bits + 31) / 32) * 4;
  if (b.size() < offset + stride * static_cast<std::size_t>(height)) return "a truncated BMP file";
  out.create(static_cast<int>(height), static_cast<int>(width), CV_8UC3);
  for (int y = 0; y < out.rows; ++y) {
    const std::uint8_t* src = b.data() + offset + stride * (bottomUp ? out.rows - 1 - y : y);
    auto* dst = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < out.cols; ++x) {
      if (bits >= 24) {
        const std::uint8_t* p = src + x * (bits / 8);
        dst[x] = cv::Vec3b(p[0], p[1], p[2]);
      } else {
        const std::size_t bit = static_cast<std::size_t>(x) * bits;
        const unsigned index = (src[bit / 8] >> (8 - bits - bit % 8)) & ((1u << bits) - 1);
        if (index >= palette.size())
          return fmt::format("a BMP palette index {} of {}", index, palette.size());
        dst[x] = palette[index];
      }
    }
  }
  return {};
}

std::string encodeBmp(std::ofstream& f, const cv::Mat& bgr) {
  const std::size_t stride = (static_cast<std::size_t>(bgr.cols) * 3 + 3) / 4 * 4;
  const std::size_t pixels = stride * bgr.rows;
  std::vector<char> header(54, 0);
  auto put32 = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) header[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
  };
  header[0] = 'B';
  header[1] = 'M';
  put32(2, static_cast<std::uint32_t>(54 + pixels));
  put32(10, 54);
  put32(14, 40);
  put32(18, static_cast<std::uint32_t>(bgr.cols));
  put32(22, static_cast<std::uint32_t>(bgr.rows));  // positive: bottom-up
  header[26] = 1;                                   // planes
  header[28] = 24;                                  // bits a pixel
  put32(34, static_cast<std::uint32_t>(pixels));
  f.write(header.data(), static_cast<std::streamsize>(header.size()));
  std::vector<char> row(stride, 0);
  for (int y = bgr.rows - 1; y >= 0; --y) {
    std::memcpy(row.data(), bgr.ptr(y), static_cast<std::size_t>(bgr.cols) * 3);
    f.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
  return {};
}

std::string encodePpm(std::ofstream& f, const cv::Mat& bgr) {
  f << "P6\n" << bgr.cols << ' ' << bgr.rows << "\n255\n";
  std::vector<char> row(static_cast<std::size_t>(bgr.cols) * 3);
  for (int y = 0; y < bgr.rows; ++y) {
    const auto* src = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      row[3 * x] = static_cast<char>(src[x][2]);
      row[3 * x + 1] = static_cast<char>(src[x][1]);
      row[3 * x + 2] = static_cast<char>(src[x][0]);
    }
    f.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
  return {};
}

cv::Mat greyToBgr(const cv::Mat& image) {
  if (image.channels() == 3) return image;
  cv::Mat bgr;
  cv::Mat planes[] = {image, image, image};
  cv::merge(planes, 3, bgr);
  return bgr;
}

}  // namespace

ImageRead readImage(const fs::path& path) {
  ImageRead r;
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    r.error = fmt::format("cannot open {}: {}", path.string(), std::strerror(errno));
    return r;
  }
  std::uint8_t magic[8] = {};
  const std::size_t got = std::fread(magic, 1, sizeof magic, file.get());
  std::rewind(file.get());
  if (got >= 8 && png_sig_cmp(magic, 0, 8) == 0) {
    if (!decodePng(file.get(), &r.bgr, &r.error)) r.bgr.release();
  } else if (got >= 3 && magic[0] == 0xff && magic[1] == 0xd8 && magic[2] == 0xff) {
    if (!decodeJpeg(file.get(), &r.bgr, &r.error)) r.bgr.release();
  } else if (got >= 2 &&
             ((magic[0] == 'P' && magic[1] >= '2' && magic[1] <= '6' && magic[1] != '4') ||
              (magic[0] == 'B' && magic[1] == 'M'))) {
    std::ifstream in(path, std::ios::binary);
    const Bytes bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    r.error = magic[0] == 'P' ? decodePnm(bytes, r.bgr) : decodeBmp(bytes, r.bgr);
    if (!r.error.empty()) r.bgr.release();
  } else {
    r.error = "not a PNG, JPEG, PPM/PGM or BMP file";
  }
  if (r.ok() && r.bgr.empty()) r.error = "an image of no pixels";
  return r;
}

std::string writeImage(const fs::path& path, const cv::Mat& image) {
  if (image.empty()) return "an empty image";
  if (image.type() != CV_8UC3 && image.type() != CV_8UC1) {
    return fmt::format("a {} image (8-bit BGR or grey only)", cv::typeToString(image.type()));
  }
  const std::string ext = lowerExtension(path);
  if (ext == ".png") return encodePng(path, image);
  if (ext != ".jpg" && ext != ".jpeg" && ext != ".ppm" && ext != ".bmp") {
    return fmt::format("unknown image extension '{}' (png, jpg, jpeg, ppm, bmp)", ext);
  }
  if (ext == ".jpg" || ext == ".jpeg") {
    File file(std::fopen(path.c_str(), "wb"));
    if (!file)
      return fmt::format("cannot open {} for writing: {}", path.string(), std::strerror(errno));
    std::string error;
    if (!encodeJpegInto(file.get(), &image, &error)) return error;
    if (std::fclose(file.release()) != 0) return fmt::format("cannot write {}", path.string());
    return {};
  }
  std::ofstream f(path, std::ios::binary);
  if (!f) return fmt::format("cannot open {} for writing: {}", path.string(), std::strerror(errno));
  const cv::Mat bgr = greyToBgr(image);
  std::string error = ext == ".ppm" ? encodePpm(f, bgr) : encodeBmp(f, bgr);
  f.close();
  if (error.empty() && !f) error = fmt::format("cannot write {}", path.string());
  return error;
}

}  // namespace naokick::vision
