#ifndef MRSLAM_RENDER_VIDEO_RECORDER_H_
#define MRSLAM_RENDER_VIDEO_RECORDER_H_

#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace cv {
class VideoWriter;
}

namespace mrslam::render {

struct VideoRecorderOptions {
  double frames_per_second = 10.0;  // playback rate of the file
};

// Writes frames of one size into a video chosen by the path's extension: ".mp4" is H.264
// (FFmpeg's libx264, which Debian's OpenCV links), anything else a Motion-JPEG AVI, through
// FFmpeg or else OpenCV's built-in writer. Throws InputError naming the path when the file
// cannot be opened.
class VideoRecorder {
 public:
  VideoRecorder(const std::string& path, cv::Size frame_size,
                const VideoRecorderOptions& options = {});
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Frames of another size are resized to the first one's.
  void Add(const cv::Mat& frame);
  // Finishes the file (also done by the destructor).
  void Close();
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }
  // Which writer took the file: "ffmpeg_h264", "ffmpeg", else "opencv_mjpeg".
  const std::string& backend() const { return backend_; }

 private:
  std::string path_;
  cv::Size size_;
  std::unique_ptr<cv::VideoWriter> writer_;
  std::string backend_;
  int frames_ = 0;
};

// STEM.mp4 (H.264, which browsers play) where this OpenCV can write it, else STEM.avi
// (Motion-JPEG). Throws InputError when neither can be opened.
std::unique_ptr<VideoRecorder> OpenRunVideo(const std::string& stem, cv::Size frame_size,
                                            const VideoRecorderOptions& options = {});

}  // namespace mrslam::render

#endif  // MRSLAM_RENDER_VIDEO_RECORDER_H_
