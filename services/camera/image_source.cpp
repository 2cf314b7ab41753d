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
  PngSequence(std::string dir, const std::string& camera) : dir_(std::move(dir)), camera_(camera) {}
  StereoImages Take(int instant) override {
    StereoImages images;
    images.left = ReadPng(ImageDumpPath(dir_, camera_, instant, true));  // left first
    images.right = ReadPng(ImageDumpPath(dir_, camera_, instant, false));
    return images;
  }

 private:
  std::string dir_;
  std::string camera_;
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

std::unique_ptr<ImageSource> OpenImageSource(const CameraSource& source,
                                             const std::string& camera) {
  const std::string path = ForCamera(source.path, camera);
  switch (source.kind) {
    case CameraSource::Kind::kRender:
      return nullptr;
    case CameraSource::Kind::kVideo:
      if (!std::filesystem::exists(path)) {
        throw std::runtime_error("video:" + path + ": no such directory or file");
      }
      if (std::filesystem::is_directory(path)) return std::make_unique<PngSequence>(path, camera);
      return OpenVideoCapture(path, VideoCaptureKind::kFile);
    case CameraSource::Kind::kDevice:
      return OpenVideoCapture(path, VideoCaptureKind::kDevice);
  }
  return nullptr;
}

}  // namespace viewplan::services
