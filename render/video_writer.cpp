#include "render/video_writer.h"

#include <filesystem>
#include <stdexcept>

#include "render/gl_renderer.h"
#include "render/image_io.h"

namespace grove::render {

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  check_frame_size(width, height);
  if (!(fps > 0 && fps <= 1000)) throw std::invalid_argument("video fps must be in (0, 1000]");
  const std::filesystem::path p(path);
  if (!p.parent_path().empty()) std::filesystem::create_directories(p.parent_path());
  for (const char* cc : {"avc1", "mp4v"}) {
    // OpenCV/FFmpeg print a warning when an encoder is absent; the fallback handles it.
    if (writer_.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc(cc[0], cc[1], cc[2], cc[3]), fps,
                     cv::Size(width, height), true) &&
        writer_.isOpened()) {
      codec_ = cc;
      return;
    }
  }
  throw std::runtime_error("cannot open a video writer for " + path + " (neither avc1 nor mp4v is available)");
}

VideoWriter::~VideoWriter() { close(); }

void VideoWriter::write(const reward::Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("video frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                ", the video is " + std::to_string(width_) + "x" + std::to_string(height_));
  writer_.write(to_bgr(frame));
  ++frames_;
}

void VideoWriter::close() {
  if (writer_.isOpened()) writer_.release();
}

VideoInfo probe_video(const std::string& path) {
  cv::VideoCapture cap(path, cv::CAP_FFMPEG);
  if (!cap.isOpened()) throw std::runtime_error("cannot open video " + path);
  VideoInfo info;
  info.width = int(cap.get(cv::CAP_PROP_FRAME_WIDTH));
  info.height = int(cap.get(cv::CAP_PROP_FRAME_HEIGHT));
  info.fps = cap.get(cv::CAP_PROP_FPS);
  cv::Mat f;
  while (cap.read(f)) ++info.frames;
  return info;
}

}  // namespace grove::render
