// MP4 output through OpenCV's VideoWriter: H.264 ('avc1') when the build has an encoder for
// it, else MPEG-4 Part 2 ('mp4v'). Every frame must have the size given at open.
#pragma once

#include <opencv2/videoio.hpp>

#include <string>

#include "engine/reward/frame_source.h"

namespace grove::render {

class VideoWriter {
 public:
  // Throws std::invalid_argument for a bad size/fps, std::runtime_error when no codec opens.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  void write(const reward::Image& frame);  // throws on a size mismatch
  void close();
  const std::string& codec() const { return codec_; }  // "avc1" or "mp4v"
  int frames() const { return frames_; }

 private:
  cv::VideoWriter writer_;
  std::string path_, codec_;
  int width_, height_, frames_ = 0;
};

struct VideoInfo {
  int frames = 0;
  int width = 0;
  int height = 0;
  double fps = 0;
};
// Reads a video back with cv::VideoCapture, counting decoded frames. Throws when unreadable.
VideoInfo probe_video(const std::string& path);

}  // namespace grove::render
