#include "image_source.hpp"

#include <filesystem>
#include <stdexcept>

#include "camera_images.hpp"
#include "png_encoding.hpp"
#include "video_capture_source.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

namespace {

// DIR/<camera>-<instant>-{left,right}.png, the layout --image-dump writes.
class PngSequence final : public ImageSource {
 public:
  PngSequence(std::string dir, const std::string& camera, const core::StereoCalibration& lens)
      : dir_(std::move(dir)),
        camera_(camera),
        left_size_(lens.left.width, lens.left.height),
        right_size_(lens.right.width, lens.right.height) {}
  StereoImages Take(int instant) override {
    StereoImages images;
    images.left = ReadPng(ImageDumpPath(dir_, camera_, instant, true), left_size_);  // left first
    images.right = ReadPng(ImageDumpPath(dir_, camera_, instant, false), right_size_);
    return images;
  }

 private:
  std::string dir_;
  std::string camera_;
  cv::Size left_size_, right_size_;
};

// `path` with every "{camera}" replaced by the camera's name.
std::string ForCamera(std::string path, const std::string& camera) {
  const std::string placeholder = "{camera}";
  for (std::size_t at = path.find(placeholder); at != std::string::npos;
       at = path.find(placeholder, at)) {
    path.replace(at, placeholder.size(), camera);
  }
  return path;
}

}  // namespace

std::unique_ptr<ImageSource> OpenImageSource(const CameraSource& source, const std::string& camera,
                                             const core::StereoCalibration& calibration) {
  const std::string path = ForCamera(source.path, camera);
  switch (source.kind) {
    case CameraSource::Kind::kRender:
      return nullptr;
    case CameraSource::Kind::kVideo:
      if (!std::filesystem::exists(path)) {
        throw std::runtime_error("video:" + path + ": no such directory or file");
      }
      if (std::filesystem::is_directory(path))
        return std::make_unique<PngSequence>(path, camera, calibration);
      return OpenVideoCapture(path, VideoCaptureKind::kFile);
    case CameraSource::Kind::kDevice:
      return OpenVideoCapture(path, VideoCaptureKind::kDevice);
  }
  return nullptr;
}

}  // namespace viewplan::services
