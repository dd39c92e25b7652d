#include "depth_fusion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include "cellmap/error.hpp"
#include "cellmap/kit/huge_pages.hpp"
#include "icp.hpp"
#include "scan_views.hpp"
#include "voxel_map.hpp"
#include "voxel_means.hpp"

namespace cellmap::mapping {

std::vector<float> ray_norms(const DepthSequence& seq) {
  std::vector<float> n(seq.rays.size());
  for (std::size_t i = 0; i < n.size(); ++i) n[i] = seq.rays[i].norm();
  return n;
}

void check_sequence(const DepthSequence& seq) {
  const std::size_t px = static_cast<std::size_t>(seq.width) * seq.height;
  if (seq.width <= 0 || seq.height <= 0) throw Error(fmt::format("depth sequence: size {}x{}", seq.width, seq.height));
  if (seq.rays.size() != px)
    throw Error(fmt::format("depth sequence: {} rays for {}x{} pixels", seq.rays.size(), seq.width, seq.height));
  if (!seq.load) throw Error("depth sequence: no frame loader");
  if (seq.frames.empty()) throw Error("depth sequence: no frames");
  if (!(seq.depth_scale > 0)) throw Error(fmt::format("depth sequence: depth scale {}", seq.depth_scale));
}

void unproject_frame(const DepthSequence& seq, std::size_t index, const DepthImage& im, const FusionOptions& o,
                     const std::vector<float>& norms, const std::vector<float>& bias,
                     const Eigen::Isometry3d& pose, std::vector<Eigen::Vector3f>& out) {
  const std::size_t px = static_cast<std::size_t>(seq.width) * seq.height;
  const std::string& src = seq.frames[index].source;
  if (im.depth.size() != px)
    throw Error(fmt::format("{}: {} depth pixels, expected {}x{}", src, im.depth.size(), seq.width, seq.height));
  const bool bright = o.min_brightness.has_value();
  if (bright && im.brightness.size() != px)
    throw Error(fmt::format("{}: min_brightness is set but the frame has no active-brightness image", src));
  const Eigen::Matrix3f R = pose.linear().cast<float>();
  const Eigen::Vector3f t = pose.translation().cast<float>();
  const float scale = static_cast<float>(seq.depth_scale);
  const float lo = static_cast<float>(o.min_range), hi = static_cast<float>(o.max_range);
  const float ab_min = bright ? static_cast<float>(*o.min_brightness) : 0.0f;
  const int s = std::max(1, o.stride);
  const bool biased = !bias.empty(), by_range = !o.range_table.empty();
  const float unscale = static_cast<float>(1.0 - o.range_scale);
  // Filled through a vector on this thread's stack: the callers keep one vector per frame side by side, and
  // pushing through their headers made two threads share those cache lines on every point.
  std::vector<Eigen::Vector3f> points;
  points.swap(out);
  points.clear();
  points.reserve(px / (static_cast<std::size_t>(s) * s) + seq.width);
  for (int v = 0; v < seq.height; v += s) {
    const std::size_t row = static_cast<std::size_t>(v) * seq.width;
    for (int u = 0; u < seq.width; u += s) {
      const std::size_t i = row + u;
      const std::uint16_t d = im.depth[i];
      if (d == 0) continue;
      const float metres = d * scale;
      const float range = metres * norms[i];
      // A zero ray has zero range and falls below any positive minimum; with min_range 0 it is caught here.
      if (range < lo || range > hi || norms[i] == 0.0f) continue;
      if (bright && im.brightness[i] < ab_min) continue;
      float m = metres * unscale;
      if (biased) m -= bias[i];
      // At the range as the rest of the correction leaves it: the one the alignment measured the table at.
      if (by_range) m -= static_cast<float>(o.range_table.at(m * norms[i])) / norms[i];
      points.push_back(R * (m * seq.rays[i]) + t);
    }
  }
  out.swap(points);
}

namespace {

// How far the sensor moved and turned: independent of where the world origin happens to be.
Eigen::Vector3d correction_of(const Eigen::Isometry3d& refined, const Eigen::Isometry3d& device, double& angle) {
  angle = Eigen::AngleAxisd(refined.linear() * device.linear().transpose()).angle() * 180.0 / M_PI;
  return refined.translation() - device.translation();
}

// Runs f(i) for frames [begin, end) in parallel; rethrows the error of the lowest failing frame.
template <class F>
void parallel_frames(std::size_t begin, std::size_t end, int threads, F&& f) {
  std::vector<std::exception_ptr> errors(end - begin);
  const std::int64_t n = static_cast<std::int64_t>(end - begin);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t k = 0; k < n; ++k) {
    try {
      f(begin + static_cast<std::size_t>(k));
    } catch (...) {
      errors[static_cast<std::size_t>(k)] = std::current_exception();
    }
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

FusionResult fuse_depth(const DepthSequence& seq, const FusionOptions& o, int threads,
                        const std::function<void(double)>& progress, VoxelMeans* into, bool delta,
                        ScanViews* views) {
  check_sequence(seq);
  threads = std::max(1, threads);
  const std::vector<float> norms = ray_norms(seq);
  const std::vector<float> bias = o.range_bias.empty() ? std::vector<float>{} : bias_table(seq, o.range_bias);
  const std::size_t frames = seq.frames.size();
  // The first chunk also sizes the output: 4 frames (one thread) misjudged the 144-frame demo walk, whose output
  // then grew once, and the grown block's page clearing doubled the node's time.
  const std::size_t chunk = o.chunk_frames ? o.chunk_frames : static_cast<std::size_t>(std::max(8, 4 * threads));
  FusionResult r;
  auto cloud = std::make_shared<PointCloud>();
  r.scans = std::make_shared<ScanSet>();
  cloud->frame = r.scans->frame = seq.frame;
  r.poses.resize(frames);
  r.corrections.resize(frames);
  r.scans->scans.resize(frames);
  // Only one chunk of frames is held apart from the output; the output is also the scans' cloud, so the points
  // exist once (the fused cloud and the scans used to be two copies).
  std::vector<std::vector<Eigen::Vector3f>> pending(std::min(chunk, frames));
  std::unique_ptr<VoxelMap> map;
  if (o.icp) map = std::make_unique<VoxelMap>(o.icp_voxel);
  IcpOptions icp;
  icp.max_distance = o.icp_max_distance;
  icp.iterations = o.icp_iterations;
  const int s = std::max(1, o.stride);
  const std::size_t per_frame =
      static_cast<std::size_t>((seq.width + s - 1) / s) * static_cast<std::size_t>((seq.height + s - 1) / s);
  auto& points = cloud->points;
  // The reduction (options.voxel): its sums are exact, so a whole walk is reduced a chunk at a time by sorting,
  // and a live run adds frame after frame to its hashed map (`into`), and both come to the same cloud.
  const bool reduce = o.voxel > 0, reduce_scans = o.scan_voxel > 0;
  const bool hashed = reduce && into && delta;
  std::optional<SortedVoxels> sorted;
  if (reduce && !hashed) sorted.emplace(o.voxel);
  std::vector<VoxelMeans> scan_means;
  if (reduce_scans) scan_means.assign(pending.size(), VoxelMeans(o.scan_voxel));
  std::vector<const std::string*> names(pending.size());
  std::optional<ScanViews> own_views;
  if (o.scan_view_cell > 0) {
    // Without the voxel reduction the scans' points are the cloud's, and an empty scan would take them from it.
    if (!reduce) throw Error("fuse_depth: scan_view_cell needs voxel: the scans and the cloud would be one");
    if (!views) views = &own_views.emplace(o.scan_view_cell, o.scan_view_angle);
  }
  if (hashed) {
    r.fresh = std::make_shared<PointCloud>();
    r.fresh->frame = seq.frame;
  }

  for (std::size_t begin = 0; begin < frames; begin += chunk) {
    const std::size_t end = std::min(frames, begin + chunk);
    // With ICP the points stay in the camera frame until the frame's pose is refined.
    parallel_frames(begin, end, threads, [&](std::size_t i) {
      thread_local DepthImage image;
      seq.load(i, image);
      unproject_frame(seq, i, image, o, norms, bias, o.icp ? Eigen::Isometry3d::Identity() : seq.frames[i].camera_to_world,
                      pending[i - begin]);
    });
    for (std::size_t i = begin; i < end; ++i) {
      auto& pts = pending[i - begin];
      r.poses[i] = seq.frames[i].camera_to_world;
      if (o.icp) {
        if (map->size() > 0 && !pts.empty()) {
          std::vector<Eigen::Vector3f> sample;
          const std::size_t step = std::max<std::size_t>(1, pts.size() / std::max<std::size_t>(1, o.icp_points));
          for (std::size_t k = 0; k < pts.size(); k += step) sample.push_back(pts[k]);
          const IcpResult res = point_to_plane_icp(sample, r.poses[i], *map, icp, threads);
          if (res.registered) {
            double angle = 0;
            r.corrections[i].translation = correction_of(res.pose, r.poses[i], angle).norm();
            r.corrections[i].angle = angle;
            r.corrections[i].registered = true;
            r.poses[i] = res.pose;
          }
        }
        const Eigen::Matrix3f R = r.poses[i].linear().cast<float>();
        const Eigen::Vector3f t = r.poses[i].translation().cast<float>();
        for (auto& p : pts) p = R * p + t;
        map->insert(pts, threads);
      }
    }
    for (std::size_t i = begin; i < end; ++i) r.points += pending[i - begin].size();
    for (std::size_t i = begin; r.fresh && i < end; ++i) {
      const auto& pts = pending[i - begin];
      if (hashed) into->add(pts, seq.frames[i].source);
      r.fresh->points.insert(r.fresh->points.end(), pts.begin(), pts.end());
    }
    if (sorted) {
      for (std::size_t i = begin; i < end; ++i) names[i - begin] = &seq.frames[i].source;
      sorted->add(pending, end - begin, names, threads);
    }
    // In frame order, after ICP has settled the poses: whether a frame's view is new does not depend on chunks.
    // A frame seen before gets an empty scan.
    for (std::size_t i = begin; views && i < end; ++i) {
      if (views->fresh(r.poses[i], seq)) ++r.views;
      else pending[i - begin].clear();
    }
    if (reduce_scans) {
      parallel_frames(begin, end, threads, [&](std::size_t i) {
        auto& pts = pending[i - begin];
        auto& m = scan_means[i - begin];
        m.clear();
        m.add(pts, seq.frames[i].source);
        pts.clear();
        m.append_means(pts);
      });
    }
    if (begin == 0) {
      // Room for the whole recording at the first chunk's rate plus a quarter, so the output is rarely moved.
      std::size_t seen = 0;
      for (std::size_t i = 0; i < end; ++i) seen += pending[i].size();
      const std::size_t estimate = seen / end * frames + seen / end * frames / 4 + seen;
      kit::reserve_huge(points, std::min(estimate, per_frame * frames));
    }
    // Appended in parallel: the copy also first-touches the output's pages, which costs more than the copy.
    std::size_t at = points.size();
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t n = pending[i - begin].size();
      r.scans->scans[i] = {r.poses[i].translation(), at, at + n};
      at += n;
    }
    // A walk whose first frames saw less than the rest outgrows the estimate: the grown block goes on huge pages
    // too, as the first one did.
    if (at > points.capacity()) kit::reserve_huge(points, std::max(at, points.capacity() + points.capacity() / 2));
    points.resize(at);  // Eigen vectors are left unset, so this touches nothing
    parallel_frames(begin, end, threads, [&](std::size_t i) {
      const auto& pts = pending[i - begin];
      std::copy(pts.begin(), pts.end(), points.begin() + static_cast<std::ptrdiff_t>(r.scans->scans[i].begin));
    });
    if (progress) progress(static_cast<double>(end) / frames);
  }
  r.scans->cloud = cloud;
  if (sorted) sorted->flush(threads);
  if (hashed) {
    r.cloud = r.fresh;  // the map's means are the caller's to take when it needs them, not at every frame
  } else if (sorted) {
    if (into) into->add(*sorted);
    r.cloud = std::make_shared<PointCloud>();
    r.cloud->frame = seq.frame;
    sorted->append_means(r.cloud->points);
  } else {
    r.cloud = cloud;
  }
  r.pixels = per_frame * frames;
  return r;
}

void check_fused(const DepthSequence& seq, const FusionOptions& o, const FusionResult& r) {
  if (r.cloud && !r.cloud->empty()) return;
  // The first frames that measured anything say why: their ranges all lie past the cut-offs (a depth scale off by
  // 1000), or no pixel has both a ray and a depth.
  const std::vector<float> norms = ray_norms(seq);
  std::vector<float> ranges;
  DepthImage im;
  for (std::size_t f = 0; f < std::min<std::size_t>(seq.frames.size(), 8) && ranges.empty(); ++f) {
    seq.load(f, im);
    for (std::size_t i = 0; i < im.depth.size() && i < norms.size(); ++i)
      if (im.depth[i] && norms[i] > 0) ranges.push_back(static_cast<float>(im.depth[i] * seq.depth_scale * norms[i]));
  }
  std::string seen = "no pixel of the first frames has both a ray and a depth";
  if (!ranges.empty()) {
    std::nth_element(ranges.begin(), ranges.begin() + ranges.size() / 2, ranges.end());
    seen = fmt::format("the measured ranges' median is {:.4g} m at {:.4g} m per depth unit", ranges[ranges.size() / 2],
                       seq.depth_scale);
  }
  const std::string& check = seq.scale_check.empty() ? std::string("is the depth scale right?") : seq.scale_check;
  throw Error(fmt::format("{}: 0 of {} pixels within {:.4g}-{:.4g} m{} ({}): nothing to map; {}",
                          seq.frames.empty() ? std::string("depth sequence") : seq.frames.front().source, r.pixels,
                          o.min_range, o.max_range, o.min_brightness ? " and bright enough" : "", seen, check));
}

}  // namespace cellmap::mapping
