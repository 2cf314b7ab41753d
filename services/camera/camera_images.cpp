#include "camera_images.hpp"

#include <filesystem>
#include <stdexcept>

#include "png_encoding.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::services {

namespace ros {

Image ImageOf(const cv::Mat& image, const std::string& frame, const Time& stamp) {
  RequireMono8(image);
  Image message;
  message.header.stamp = stamp;
  message.header.frame_id = frame;
  message.height = static_cast<std::uint32_t>(image.rows);
  message.width = static_cast<std::uint32_t>(image.cols);
  message.encoding = "mono8";
  message.is_bigendian = 0;
  message.step = message.width;  // one byte a pixel, rows packed
  message.data.resize(static_cast<std::size_t>(image.rows) * static_cast<std::size_t>(image.cols));
  for (int row = 0; row < image.rows; ++row) {
    const std::uint8_t* pixels = image.ptr<std::uint8_t>(row);
    std::copy(pixels, pixels + image.cols, message.data.begin() + row * image.cols);
  }
  return message;
}

CompressedImage CompressedImageOf(const std::vector<std::uint8_t>& png, const std::string& frame,
                                  const Time& stamp) {
  CompressedImage message;
  message.header.stamp = stamp;
  message.header.frame_id = frame;
  message.format = "mono8; png compressed";  // ORIG_PIXFMT; CODEC compressed (the .msg's)
  message.data.assign(png.begin(), png.end());
  return message;
}

}  // namespace ros

std::string ImageDumpPath(const std::string& dir, const std::string& camera, int instant,
                          bool left) {
  return dir + "/" + camera + "-" + std::to_string(instant) + (left ? "-left.png" : "-right.png");
}

CameraImages::CameraImages(transport::Participant& participant, const RunSettings& settings,
                           const std::string& camera)
    : camera_(camera), dump_dir_(settings.image_dump_dir) {
  if (!dump_dir_.empty()) {
    std::error_code error;
    std::filesystem::create_directories(dump_dir_, error);
    if (error) {
      throw std::runtime_error("image-dump: cannot make directory " + dump_dir_ + ": " +
                               error.message());
    }
  }
  const std::string& ns = settings.ros_namespace;
  for (const bool left : {true, false}) {
    const int eye = left ? 0 : 1;
    if (settings.ros_images == RosImages::kRaw) {
      raw_[eye].emplace(participant.CreateWriter<ros::Image>(
          ros::ImageTopic(ns, camera, left, false), ros::SensorDataQos()));
    } else if (settings.ros_images == RosImages::kCompressed) {
      compressed_[eye].emplace(participant.CreateWriter<ros::CompressedImage>(
          ros::ImageTopic(ns, camera, left, true), ros::SensorDataQos()));
    }
  }
}

void CameraImages::Show(const cv::Mat& left, const cv::Mat& right, int instant,
                        const ros::Time& stamp) {
  for (const bool is_left : {true, false}) {
    const cv::Mat& image = is_left ? left : right;
    const int eye = is_left ? 0 : 1;
    const std::string frame = ros::EyeOpticalFrame(camera_, is_left);
    if (raw_[eye]) {
      ros::Image message = ros::ImageOf(image, frame, stamp);
      raw_[eye]->Write(message);
    }
    if (!compressed_[eye] && dump_dir_.empty()) continue;
    const std::vector<std::uint8_t> png = EncodePng(image);  // once, for both
    if (compressed_[eye]) {
      ros::CompressedImage message = ros::CompressedImageOf(png, frame, stamp);
      compressed_[eye]->Write(message);
    }
    if (!dump_dir_.empty()) WriteFile(png, ImageDumpPath(dump_dir_, camera_, instant, is_left));
  }
}

const transport::Writer<ros::Image>* CameraImages::raw(bool left) const {
  const auto& writer = raw_[left ? 0 : 1];
  return writer ? &*writer : nullptr;
}

const transport::Writer<ros::CompressedImage>* CameraImages::compressed(bool left) const {
  const auto& writer = compressed_[left ? 0 : 1];
  return writer ? &*writer : nullptr;
}

}  // namespace viewplan::services
