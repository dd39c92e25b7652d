#include "pose_files.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cellmap/error.hpp"
#include "cellmap/types/transform.hpp"
#include "text_lines.hpp"

namespace cellmap::mapping {

namespace {

Eigen::Matrix4d matrix_from(const std::vector<std::string>& f, std::size_t first, const std::string& where) {
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) m(k / 4, k % 4) = parse_real(f[first + k], where);
  return m;
}

}  // namespace

std::vector<TimedPose> read_timed_matrices(const std::filesystem::path& file, const std::string& what) {
  std::vector<TimedPose> out;
  for (const auto& l : read_text_lines(file, what)) {
    const std::string where = fmt::format("{}: line {}", what, l.number);
    const auto f = split_fields(l.text);
    if (f.size() != 17)
      throw Error(fmt::format("{}: expected 17 values (timestamp and a 4x4 matrix), got {}", where, f.size()));
    TimedPose p;
    p.timestamp = parse_integer(f[0], where);
    p.line = l.number;
    p.pose = checked_rigid(matrix_from(f, 1, where), fmt::format("{} (timestamp {})", where, p.timestamp));
    out.push_back(p);
  }
  if (out.empty()) throw Error(what + ": no poses");
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.timestamp < b.timestamp; });
  return out;
}

Eigen::Isometry3d read_matrix_file(const std::filesystem::path& file, const std::string& what) {
  std::vector<std::string> all;
  int last = 0;
  for (const auto& l : read_text_lines(file, what)) {
    for (auto& t : split_fields(l.text)) all.push_back(std::move(t));
    last = l.number;
  }
  if (all.size() != 16)
    throw Error(fmt::format("{}: expected a 4x4 matrix (16 values), got {} values in {} lines", what, all.size(), last));
  return checked_rigid(matrix_from(all, 0, what), what);
}

std::vector<LogPose> read_redwood_log(const std::filesystem::path& file, const std::string& what) {
  const auto lines = read_text_lines(file, what);
  std::vector<LogPose> out;
  for (std::size_t i = 0; i < lines.size();) {
    const std::string where = fmt::format("{}: line {}", what, lines[i].number);
    const auto head = split_fields(lines[i].text);
    if (head.size() != 3)
      throw Error(fmt::format("{}: expected an entry header 'i j n' (3 integers), got {} values", where, head.size()));
    LogPose p;
    p.frame = static_cast<int>(parse_integer(head[0], where));
    p.line = lines[i].number;
    std::vector<std::string> vals;
    for (int r = 1; r <= 4; ++r) {
      if (i + r >= lines.size())
        throw Error(fmt::format("{}: entry for frame {} has {} of 4 matrix rows (file ends)", where, p.frame, r - 1));
      const auto row = split_fields(lines[i + r].text);
      if (row.size() != 4)
        throw Error(fmt::format("{}: line {}: matrix row of frame {} has {} values, expected 4", what,
                                lines[i + r].number, p.frame, row.size()));
      vals.insert(vals.end(), row.begin(), row.end());
    }
    p.pose = checked_rigid(matrix_from(vals, 0, where), fmt::format("{} (frame {})", where, p.frame));
    out.push_back(p);
    i += 5;
  }
  if (out.empty()) throw Error(what + ": no poses");
  return out;
}

std::vector<StampedPose> read_tum_trajectory(const std::filesystem::path& file, const std::string& what) {
  std::vector<StampedPose> out;
  for (const auto& l : read_text_lines(file, what)) {
    const std::string where = fmt::format("{}: line {}", what, l.number);
    const auto f = split_fields(l.text);
    if (f.size() != 8)
      throw Error(fmt::format("{}: expected 8 values (timestamp tx ty tz qx qy qz qw), got {}", where, f.size()));
    double v[8];
    for (int k = 0; k < 8; ++k) v[k] = parse_real(f[k], where);
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    const double norm = q.norm();
    // The files round to 4 decimals: a norm this far from one is a broken line, not rounding.
    if (std::abs(norm - 1.0) > 1e-2)
      throw Error(fmt::format("{} (time {}): not a rigid pose: quaternion norm {:.6f}", where, f[0], norm));
    StampedPose p;
    p.time = v[0];
    p.line = l.number;
    p.pose = Eigen::Isometry3d::Identity();
    p.pose.linear() = q.normalized().toRotationMatrix();
    p.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    out.push_back(p);
  }
  if (out.empty()) throw Error(what + ": no poses");
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return out;
}

}  // namespace cellmap::mapping

namespace cellmap::mapping {

Eigen::Isometry3d timed_pose(const std::vector<TimedPose>& poses, const std::vector<std::int64_t>& keys,
                             std::int64_t timestamp, std::int64_t tolerance, const std::string& poses_what,
                             const std::string& frame_label) {
  std::int64_t gap = 0;
  const long i = nearest_within(keys, timestamp, tolerance, gap);
  if (i < 0)
    throw Error(fmt::format("{}: no pose for {} within {} ticks (nearest pose is {} ticks away)", poses_what,
                            frame_label, tolerance, gap));
  return poses[static_cast<std::size_t>(i)].pose;
}

}  // namespace cellmap::mapping
