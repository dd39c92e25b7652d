#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cellmap::mapping {

// A 4x4 read as 16 values row by row, column-vector convention (translation in the last column), checked rigid.
struct TimedPose {
  std::int64_t timestamp = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int line = 0;
};
// Lines "timestamp m00 m01 ... m33", separated by commas and/or spaces: StreamRecorder's `*_rig2world.txt`,
// and the poses file of mapping.read_hl2ss. Returned sorted by timestamp.
std::vector<TimedPose> read_timed_matrices(const std::filesystem::path& file, const std::string& what);

// Exactly 16 numbers over any number of lines (StreamRecorder `*_extrinsics.txt`, 7-Scenes `*.pose.txt`).
Eigen::Isometry3d read_matrix_file(const std::filesystem::path& file, const std::string& what);

// Redwood / Open3D `.log`: per entry a line "i j n" then 4 rows of 4 values (camera to world).
struct LogPose {
  int frame = 0;  // the first number of the header line
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int line = 0;
};
std::vector<LogPose> read_redwood_log(const std::filesystem::path& file, const std::string& what);

// TUM `groundtruth.txt`: "timestamp tx ty tz qx qy qz qw" (seconds, metres, unit quaternion). Sorted by time.
struct StampedPose {
  double time = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int line = 0;
};
std::vector<StampedPose> read_tum_trajectory(const std::filesystem::path& file, const std::string& what);

// Index of the entry of sorted `keys` nearest to `t`, or -1 when it is farther than `tolerance`; `gap` receives
// the distance to the nearest entry (also when it is too far).
template <class K>
long nearest_within(const std::vector<K>& keys, K t, K tolerance, K& gap) {
  if (keys.empty()) { gap = K(-1); return -1; }
  auto it = std::lower_bound(keys.begin(), keys.end(), t);
  long best = -1;
  if (it != keys.end()) { best = static_cast<long>(it - keys.begin()); gap = *it - t; }
  if (it != keys.begin()) {
    const K g = t - *(it - 1);
    if (best < 0 || g < gap) { best = static_cast<long>(it - keys.begin()) - 1; gap = g; }
  }
  return gap <= tolerance ? best : -1;
}

}  // namespace cellmap::mapping

namespace cellmap::mapping {

// The pose of the frame at `timestamp`: exact, or the nearest within `tolerance` ticks. Throws Error
// "<poses_what>: no pose for <frame_label> ..." otherwise.
Eigen::Isometry3d timed_pose(const std::vector<TimedPose>& poses, const std::vector<std::int64_t>& keys,
                             std::int64_t timestamp, std::int64_t tolerance, const std::string& poses_what,
                             const std::string& frame_label);

}  // namespace cellmap::mapping
