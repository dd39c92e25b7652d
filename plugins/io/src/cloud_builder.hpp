#pragma once
#include <cmath>
#include <cstddef>
#include <fmt/format.h>
#include <string>

#include "file_buffer.hpp"
#include "formats.hpp"

namespace cellmap::io {

// Collects points in file order, applying the NaN policy the same way for every reader.
class CloudBuilder {
 public:
  CloudBuilder(const std::string& file, const CloudReadOptions& opt, bool normals, bool colors,
               std::size_t expected)
      : file_(file), opt_(opt), cloud_(std::make_shared<PointCloud>()) {
    cloud_->points.reserve(expected);
    if (normals) cloud_->normals.reserve(expected);
    if (colors) cloud_->colors.reserve(expected);
    normals_ = normals;
    colors_ = colors;
    expected_ = expected ? expected : 1;
  }

  // False when the point was dropped; `line` (0: binary) only shapes the error.
  bool keep(float x, float y, float z, std::size_t index, int line) {
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) {
      if (!opt_.drop_nan) {
        const std::string what = fmt::format("point {} has a non-finite coordinate ({}, {}, {})", index, x, y, z);
        if (line > 0) fail_line(file_, line, what);
        fail(file_, what);
      }
      ++dropped_;
      return false;
    }
    cloud_->points.emplace_back(x, y, z);
    if (opt_.progress && (index & 0xffff) == 0) opt_.progress(double(index) / double(expected_));
    return true;
  }
  void normal(float x, float y, float z) { cloud_->normals.emplace_back(x, y, z); }
  void color(std::uint32_t c) { cloud_->colors.push_back(c & 0xffffffu); }

  CloudReadResult finish(std::string type, std::string encoding) {
    if (cloud_->points.empty() && !opt_.allow_empty) {
      if (dropped_ > 0)
        fail(file_, fmt::format("every one of its {} points has a non-finite coordinate: no point to map", dropped_));
      fail(file_, "holds no points: nothing to map");
    }
    CloudReadResult r;
    if (dropped_ * 4 > cloud_->points.capacity()) {  // an organized cloud that was mostly NaN
      cloud_->points.shrink_to_fit();
      cloud_->normals.shrink_to_fit();
      cloud_->colors.shrink_to_fit();
    }
    r.cloud = std::move(cloud_);
    r.file_type = std::move(type);
    r.encoding = std::move(encoding);
    r.nan_dropped = dropped_;
    if (opt_.progress) opt_.progress(1.0);
    return r;
  }

 private:
  const std::string& file_;
  const CloudReadOptions& opt_;
  std::shared_ptr<PointCloud> cloud_;
  bool normals_ = false, colors_ = false;
  std::size_t expected_ = 1;
  std::size_t dropped_ = 0;
};

}  // namespace cellmap::io
