#include "video_capture_source.hpp"

#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace viewplan::services {

namespace {

class VideoCaptureSource final : public ImageSource {
 public:
  VideoCaptureSource(const std::string& path, VideoCaptureKind kind) : path_(path), kind_(kind) {
    const bool device = kind == VideoCaptureKind::kDevice;
    if (!capture_.open(path, device ? cv::CAP_V4L2 : cv::CAP_ANY)) {
      throw std::runtime_error("cannot open " + std::string(device ? "device " : "video file ") +
                               path + " (cv::VideoCapture)");
    }
    // A device keeps one frame, so that each instant takes a fresh one.
    if (device) capture_.set(cv::CAP_PROP_BUFFERSIZE, 1);
  }

  StereoImages Take(int instant) override {
    cv::Mat frame;
    if (kind_ == VideoCaptureKind::kDevice) {
      if (!capture_.read(frame)) throw std::runtime_error(path_ + ": the device gave no frame");
      return SplitSideBySide(frame, path_);
    }
    if (instant < next_frame_) {
      throw std::runtime_error(path_ + ": frame " + std::to_string(instant) +
                               " asked for again (a video is read forward only)");
    }
    // Frame k is instant k; real time may skip instants, and so skips their frames.
    while (next_frame_ <= instant) {
      if (!capture_.read(frame)) {
        throw std::runtime_error(path_ + " has no frame " + std::to_string(instant) +
                                 " (it ends after " + std::to_string(next_frame_) + " frames)");
      }
      ++next_frame_;
    }
    return SplitSideBySide(frame, path_ + ", frame " + std::to_string(instant));
  }

 private:
  std::string path_;
  VideoCaptureKind kind_;
  cv::VideoCapture capture_;
  int next_frame_ = 0;
};

}  // namespace

std::unique_ptr<ImageSource> OpenVideoCapture(const std::string& path, VideoCaptureKind kind) {
  return std::make_unique<VideoCaptureSource>(path, kind);
}

}  // namespace viewplan::services
