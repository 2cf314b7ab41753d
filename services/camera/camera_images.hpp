// What a camera of the image model shows of its images (issue 17): the rendered left and
// right images for ROS 2 viewers (rviz2's Camera display, Foxglove's Image panel), raw or
// PNG-compressed by --ros-images, and, for debugging, each image as a PNG file
// (--image-dump). The images are what the detector was given, pixel for pixel.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "viewplan/core/roles.hpp"
#include "viewplan/services/ros_outputs.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

namespace ros {

/// `image` (8-bit, one channel) as sensor_msgs/Image "mono8" in `frame`.
Image ImageOf(const cv::Mat& image, const std::string& frame, const Time& stamp);
/// The PNG of an image (EncodePng) as sensor_msgs/CompressedImage, in image_transport's
/// format "mono8; png compressed".
CompressedImage CompressedImageOf(const std::vector<std::uint8_t>& png, const std::string& frame,
                                  const Time& stamp);
}  // namespace ros

/// DIR/<camera>-<instant>-<left|right>.png, e.g. "dump/tele-7-left.png".
std::string ImageDumpPath(const std::string& dir, const std::string& camera, int instant,
                          bool left);

class CameraImages {
 public:
  /// Writers for `settings.ros_images` (none: no writer); throws std::runtime_error if
  /// the dump directory cannot be made.
  CameraImages(transport::Participant& participant, const RunSettings& settings,
               const std::string& camera);

  /// Publishes and dumps, as the settings ask, the images of `instant`.
  void Show(const cv::Mat& left, const cv::Mat& right, int instant, const ros::Time& stamp);

  /// The writers that publish (for Service::WatchRosWriter); null without.
  const transport::Writer<ros::Image>* raw(bool left) const;
  const transport::Writer<ros::CompressedImage>* compressed(bool left) const;

 private:
  std::string camera_;
  std::string dump_dir_;
  std::optional<transport::Writer<ros::Image>> raw_[2];  // [0] left, [1] right
  std::optional<transport::Writer<ros::CompressedImage>> compressed_[2];
};

}  // namespace viewplan::services
