#include "render/video_recorder.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/errors.h"

namespace mrslam::render {

namespace {

bool EndsWithMp4(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".mp4") == 0;
}

bool TryOpen(cv::VideoWriter* writer, const std::string& path, int backend, int fourcc, double fps,
             cv::Size size) {
  try {
    return writer->open(path, backend, fourcc, fps, size, true);
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace

VideoRecorder::VideoRecorder(const std::string& path, cv::Size frame_size,
                             const VideoRecorderOptions& options)
    : path_(path), size_(frame_size), writer_(std::make_unique<cv::VideoWriter>()) {
  if (!(options.frames_per_second > 0.0)) {
    throw InputError(path + ": video frames_per_second must be > 0");
  }
  const double fps = options.frames_per_second;
  if (EndsWithMp4(path)) {
    // H.264 in 4:2:0 wants even sides; frames are scaled to this size anyway.
    size_ = cv::Size(std::max(2, size_.width & ~1), std::max(2, size_.height & ~1));
    if (TryOpen(writer_.get(), path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
                fps, size_)) {
      backend_ = "ffmpeg_h264";
      return;
    }
    throw InputError(path + ": cannot open an H.264 MP4 for writing");
  }
  // FFmpeg's Motion-JPEG encoder first: OpenCV's own (CAP_OPENCV_MJPEG) writes the odd
  // corrupt frame on busy images in 4.6 (opencv/opencv#19634, #24171), so it is only the
  // fallback for a build without FFmpeg.
  const int mjpeg = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  if (TryOpen(writer_.get(), path, cv::CAP_FFMPEG, mjpeg, fps, size_)) {
    backend_ = "ffmpeg";
  } else if (TryOpen(writer_.get(), path, cv::CAP_OPENCV_MJPEG, mjpeg, fps, size_)) {
    backend_ = "opencv_mjpeg";
  } else {
    throw InputError(path + ": cannot open a Motion-JPEG AVI for writing");
  }
}

std::unique_ptr<VideoRecorder> OpenRunVideo(const std::string& stem, cv::Size frame_size,
                                            const VideoRecorderOptions& options) {
  try {
    return std::make_unique<VideoRecorder>(stem + ".mp4", frame_size, options);
  } catch (const InputError&) {
    std::remove((stem + ".mp4").c_str());  // an H.264 writer that failed may leave a stub
    return std::make_unique<VideoRecorder>(stem + ".avi", frame_size, options);
  }
}

VideoRecorder::~VideoRecorder() { Close(); }

void VideoRecorder::Add(const cv::Mat& frame) {
  if (!writer_ || !writer_->isOpened()) return;
  if (frame.size() == size_) {
    writer_->write(frame);
  } else {
    cv::Mat resized;
    cv::resize(frame, resized, size_);
    writer_->write(resized);
  }
  ++frames_;
}

void VideoRecorder::Close() {
  if (writer_ && writer_->isOpened()) writer_->release();
}

}  // namespace mrslam::render
