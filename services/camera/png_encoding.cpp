#include "png_encoding.hpp"

#include <png.h>
#include <zlib.h>

#include <fstream>
#include <stdexcept>

namespace viewplan::services {

namespace {

void Append(png_structp png, png_bytep data, png_size_t length) {
  auto* bytes = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  bytes->insert(bytes->end(), data, data + length);
}

void Flush(png_structp) {}

// libpng reports errors by longjmp to the setjmp here, so this frame holds nothing with a
// destructor (libpng's own rule); false if libpng failed (it has printed why).
bool EncodeInto(const cv::Mat& image, std::vector<std::uint8_t>* bytes) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, bytes, Append, Flush);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);  // one filter: no trial of five
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < image.rows; ++row) {
    png_write_row(png, image.ptr<std::uint8_t>(row));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void RequireMono8(const cv::Mat& image) {
  if (image.type() != CV_8UC1 || image.empty()) {
    throw std::invalid_argument("a camera image must be 8-bit with one channel (mono8)");
  }
}

std::vector<std::uint8_t> EncodePng(const cv::Mat& image) {
  RequireMono8(image);
  std::vector<std::uint8_t> bytes;
  bytes.reserve(image.total() + image.total() / 8 + 1024);  // noise: about the raw size
  if (!EncodeInto(image, &bytes)) throw std::runtime_error("PNG encoding failed (libpng)");
  return bytes;
}

cv::Mat ReadPng(const std::string& path, std::optional<cv::Size> size) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    throw std::runtime_error("cannot read " + path + ": " + png.message);
  }
  if (size && (static_cast<int>(png.width) != size->width ||
               static_cast<int>(png.height) != size->height)) {
    png_image_free(&png);
    throw std::runtime_error("cannot read " + path + ": " + std::to_string(png.width) + " x " +
                             std::to_string(png.height) + " pixels, not the calibration's " +
                             std::to_string(size->width) + " x " + std::to_string(size->height));
  }
  png.format = PNG_FORMAT_GRAY;
  cv::Mat image(static_cast<int>(png.height), static_cast<int>(png.width), CV_8UC1);
  if (png_image_finish_read(&png, nullptr, image.data, static_cast<png_int_32>(image.step[0]),
                            nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("cannot decode " + path + ": " + why);
  }
  return image;
}

void WriteFile(const std::vector<std::uint8_t>& bytes, const std::string& path) {
  std::ofstream file(path, std::ios::binary);
  file.write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  if (!file.flush()) throw std::runtime_error("cannot write " + path);
}

}  // namespace viewplan::services
