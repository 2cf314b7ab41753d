// pack_stereo_video DUMP CAMERA INSTANTS OUT: the test's own stereo video, from a camera's
// --image-dump (DUMP/<camera>-<k>-{left,right}.png, k < INSTANTS): each frame the left and
// right images side by side, FFV1 (lossless) grey, for --source video:FILE.
#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: pack_stereo_video DUMP CAMERA INSTANTS OUT\n";
    return 2;
  }
  const std::string dump = argv[1], camera = argv[2], out = argv[4];
  const int instants = std::stoi(argv[3]);
  cv::VideoWriter writer;
  for (int k = 0; k < instants; ++k) {
    const std::string stem = dump + "/" + camera + "-" + std::to_string(k);
    const cv::Mat left = cv::imread(stem + "-left.png", cv::IMREAD_GRAYSCALE);
    const cv::Mat right = cv::imread(stem + "-right.png", cv::IMREAD_GRAYSCALE);
    if (left.empty() || right.empty()) {
      std::cerr << "pack_stereo_video: cannot read " << stem << "-{left,right}.png\n";
      return 1;
    }
    cv::Mat frame;
    cv::hconcat(left, right, frame);
    // FFmpeg's writer drops an odd last row: the test's scenario has even images.
    if (frame.rows % 2 != 0) {
      std::cerr << "pack_stereo_video: images " << frame.rows << " px high, odd\n";
      return 1;
    }
    if (!writer.isOpened() &&
        !writer.open(out, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 10.0,
                     frame.size(), false)) {
      std::cerr << "pack_stereo_video: cannot write " << out << "\n";
      return 1;
    }
    writer.write(frame);
  }
  return 0;
}
