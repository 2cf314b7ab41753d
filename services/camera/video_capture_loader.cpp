#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

#include "video_capture_source.hpp"

namespace viewplan::services {

namespace {

// The module's entry point, loaded once for the process (and never unloaded: the sources
// it makes run its code until the process ends).
OpenVideoCaptureFunction LoadModule(const std::string& asked_for) {
  const std::filesystem::path module =
      std::filesystem::read_symlink("/proc/self/exe").parent_path() / kVideoCaptureModule;
  if (!std::filesystem::exists(module)) {
    throw std::invalid_argument(
        asked_for + ": this installation reads no video files or devices: it has no " +
        module.string() + " (built with VIEWPLAN_VIDEOIO=OFF, as the container image is); a " +
        "directory of PNGs (video:DIR) it reads");
  }
  void* handle = dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
    throw std::runtime_error("cannot load " + module.string() + ": " + dlerror());
  void* entry = dlsym(handle, kVideoCaptureEntry);
  if (entry == nullptr) {
    throw std::runtime_error(module.string() + " has no " + kVideoCaptureEntry);
  }
  return reinterpret_cast<OpenVideoCaptureFunction>(entry);
}

}  // namespace

std::unique_ptr<ImageSource> OpenVideoCapture(const std::string& path, VideoCaptureKind kind) {
  const bool device = kind == VideoCaptureKind::kDevice;
  static const OpenVideoCaptureFunction open =
      LoadModule((device ? "device " : "video file ") + path);
  char error[1024] = "";
  ImageSource* source = open(path.c_str(), device ? 1 : 0, error, sizeof error);
  if (source == nullptr) throw std::runtime_error(error);
  return std::unique_ptr<ImageSource>(source);
}

}  // namespace viewplan::services
