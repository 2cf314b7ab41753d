// libviewplan_video_capture.so: stereo video files and devices with cv::VideoCapture
// (video_capture_source.hpp says why a module).
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>

#include "video_capture_source.hpp"

namespace viewplan::services {

namespace {

// Both eyes of a side-by-side stereo frame (the left image in its left half, as stereo USB
// cameras and most stereo videos give them), converted to 8-bit grey.
StereoImages SplitSideBySide(const cv::Mat& frame, const std::string& where) {
  if (frame.depth() != CV_8U || (frame.channels() != 1 && frame.channels() != 3)) {
    throw std::runtime_error(where + ": a frame that is not 8-bit grey or colour");
  }
  if (frame.cols % 2 != 0) {
    throw std::runtime_error(where + ": a frame " + std::to_string(frame.cols) +
                             " px wide, which no side-by-side stereo pair is (odd)");
  }
  cv::Mat grey = frame;
  // For R = G = B this is the grey value itself: OpenCV's weights sum to 1 exactly.
  if (frame.channels() == 3) cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  const int half = grey.cols / 2;
  return {grey(cv::Rect(0, 0, half, grey.rows)).clone(),
          grey(cv::Rect(half, 0, half, grey.rows)).clone()};
}

class VideoCaptureSource final : public ImageSource {
 public:
  VideoCaptureSource(const std::string& path, VideoCaptureKind kind) : path_(path), kind_(kind) {
    const bool device = kind == VideoCaptureKind::kDevice;
    if (!capture_.open(path, device ? cv::CAP_V4L2 : cv::CAP_FFMPEG)) {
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

}  // namespace viewplan::services

// The module's entry point (video_capture_source.hpp): no exception crosses it.
extern "C" viewplan::services::ImageSource* viewplan_open_video_capture(const char* path,
                                                                        int device, char* error,
                                                                        std::size_t error_size) {
  using viewplan::services::VideoCaptureKind;
  try {
    return new viewplan::services::VideoCaptureSource(
        path, device != 0 ? VideoCaptureKind::kDevice : VideoCaptureKind::kFile);
  } catch (const std::exception& failure) {
    std::snprintf(error, error_size, "%s", failure.what());
    return nullptr;
  }
}
