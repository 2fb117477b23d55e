#pragma once
// MP4 video from rendered frames (issue 12: `lgp-workbench --headless ... --video OUT.mp4`),
// encoded in process with Debian's FFmpeg libraries (libavcodec, libavformat, libswscale): H.264
// through libx264 when the build of libavcodec has it (Debian's does), else FFmpeg's own MPEG-4
// part 2 encoder. In process rather than piping into the `ffmpeg` program, so that the workbench
// needs no executable on PATH, errors come back as exceptions with FFmpeg's reason, and the
// settings that make the output reproducible (one encoder thread, bit-exact muxing, no
// timestamps from the clock) are set in one place. Kept inside video.cpp; the libav headers do
// not leak.

#include <memory>
#include <string>

#include "lgp/render/image.hpp"

namespace lgp::render {

struct VideoOptions {
  int fps = 30;       // frames per second of the file, 1..240
  std::string codec;  // "" (libx264, else mpeg4), "libx264" or "mpeg4"
  int quality = 20;   // libx264: constant rate factor (0 lossless .. 51); mpeg4: qscale
                      // derived from it; lower is better
};

/// Writes frames of one size into an MP4 file. The file appears at `path` only when finish()
/// succeeds (it is written to "<path>.tmp" and renamed): a writer destroyed before, or a failure,
/// leaves no file. Same frames and options: the same bytes.
class VideoWriter {
 public:
  /// Opens the encoder for frames of width x height pixels (both >= 2; odd sizes are encoded
  /// with the last column / row dropped, as yuv420p needs even sizes). Throws
  /// std::runtime_error naming the path and FFmpeg's reason.
  VideoWriter(const std::string& path, int width, int height, const VideoOptions& options = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes one frame (RGBA, the size given to the constructor). Throws std::runtime_error.
  void add(const Image& frame);
  /// Flushes the encoder, writes the trailer and moves the file into place. Throws.
  void finish();

  int frames() const;                // frames added so far
  const std::string& codec() const;  // the encoder in use: "libx264" or "mpeg4"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a video file holds, read back with libavformat (tests, `--video` checks).
struct VideoInfo {
  int frames = 0;  // decoded-stream packets of the video stream (one per frame)
  int width = 0, height = 0;
  double fps = 0;
  std::string codec;  // libavcodec's name of the stream's codec: "h264", "mpeg4"
};
/// Throws std::runtime_error naming the path when it is not a readable video.
VideoInfo probeVideo(const std::string& path);

}  // namespace lgp::render
