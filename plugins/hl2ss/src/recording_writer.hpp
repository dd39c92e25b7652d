#pragma once
// Writes a live capture in HoloLens2ForCV's StreamRecorder layout (cellmap/kit/stream_recorder.hpp), the folder
// form, as mapping.read_stream_recorder reads it. Each frame is on disk, whole, when add() returns: a capture that ends
// at any point (the headset gone, Ctrl-C, a kill) leaves a recording that reads.
#include <cstdio>
#include <filesystem>

#include "cellmap/kit/hl2ss_calibration.hpp"
#include "cellmap/kit/stream_recorder.hpp"
#include "longthrow.hpp"

namespace cellmap::hl2ss {

class RecordingWriter {
 public:
  // Throws Error for a folder that exists and is not empty (a capture never writes over a recording).
  static void refuse_existing(const std::filesystem::path& folder);
  RecordingWriter(const std::filesystem::path& folder, const kit::Hl2ssCalibration& calibration);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  // The pose line first, then the images: a kill between them leaves a pose without a frame, which no reader
  // minds; never a frame without its pose.
  void add(const Frame& f);

 private:
  kit::StreamRecorderLayout layout_;
  std::FILE* poses_ = nullptr;
};

}  // namespace cellmap::hl2ss
