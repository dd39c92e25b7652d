#include "stream_recorder.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

#include "cellmap/error.hpp"

namespace cellmap::sim {
namespace fs = std::filesystem;

std::string pgm16(const std::vector<std::uint16_t>& px, int w, int h) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n65535\n";
  const std::size_t head = s.size();
  s.resize(head + px.size() * 2);
  for (std::size_t i = 0; i < px.size(); ++i) {
    s[head + 2 * i] = static_cast<char>(px[i] >> 8);
    s[head + 2 * i + 1] = static_cast<char>(px[i] & 0xff);
  }
  return s;
}

std::string lut_bytes(const RayTable& rays) {
  std::string s(rays.rays.size() * 12, '\0');
  for (std::size_t i = 0; i < rays.rays.size(); ++i) std::memcpy(&s[i * 12], rays.rays[i].data(), 12);
  return s;
}

std::string matrix_csv(const Eigen::Matrix4d& m) {
  std::string s;
  char buf[40];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buf, sizeof buf, "%.9g", m(r, c));
      if (!s.empty()) s += ',';
      s += buf;
    }
  return s;
}

namespace {
void write_file(const fs::path& p, const std::string& data) {
  std::ofstream out(p, std::ios::binary);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  if (!out) throw Error(p.string() + ": cannot write");
}
}  // namespace

TarWriter::TarWriter(const fs::path& file) : path_(file) {
  f_ = std::fopen(file.c_str(), "wb");
  if (!f_) throw Error(file.string() + ": cannot write");
}

void TarWriter::add(const std::string& name, const std::string& data) {
  if (name.size() >= 100) throw Error(path_.string() + ": member name too long: " + name);
  char h[512] = {};
  std::memcpy(h, name.data(), name.size());
  std::snprintf(h + 100, 8, "%07o", 0644);
  std::snprintf(h + 108, 8, "%07o", 0);
  std::snprintf(h + 116, 8, "%07o", 0);
  std::snprintf(h + 124, 12, "%011llo", static_cast<unsigned long long>(data.size()));
  std::snprintf(h + 136, 12, "%011o", 0);
  h[156] = '0';
  std::memcpy(h + 257, "ustar", 6);
  std::memcpy(h + 263, "00", 2);
  std::memset(h + 148, ' ', 8);
  unsigned sum = 0;
  for (unsigned char c : h) sum += c;
  std::snprintf(h + 148, 8, "%06o", sum);
  h[155] = ' ';
  std::fwrite(h, 1, 512, f_);
  std::fwrite(data.data(), 1, data.size(), f_);
  static const char zeros[512] = {};
  if (data.size() % 512) std::fwrite(zeros, 1, 512 - data.size() % 512, f_);
}

void TarWriter::close() {
  if (!f_) return;
  static const char zeros[1024] = {};
  std::fwrite(zeros, 1, 1024, f_);
  const bool bad = std::ferror(f_) != 0;
  std::fclose(f_);
  f_ = nullptr;
  if (bad) throw Error(path_.string() + ": write failed");
}

TarWriter::~TarWriter() {
  if (f_) std::fclose(f_);
}

void write_recording(const fs::path& dir, const RayTable& rays, const std::vector<RecordingFrame>& frames,
                     RecordingLayout layout) {
  fs::create_directories(dir);
  const std::string name = kSensorName;
  write_file(dir / (name + "_lut.bin"), lut_bytes(rays));
  write_file(dir / (name + "_extrinsics.txt"), matrix_csv(rays.rig_to_camera.matrix()) + "\n");
  std::string poses;
  for (const auto& f : frames) poses += std::to_string(f.ticks) + "," + matrix_csv(f.rig_to_world.matrix()) + "\n";
  write_file(dir / (name + "_rig2world.txt"), poses);

  const bool folder = layout != RecordingLayout::Tar, tar = layout != RecordingLayout::Folder;
  if (folder) fs::create_directories(dir / name);
  std::unique_ptr<TarWriter> tw;
  if (tar) tw = std::make_unique<TarWriter>(dir / (name + ".tar"));
  for (const auto& f : frames) {
    const std::string ts = std::to_string(f.ticks);
    // The device writes the brightness image first, then the depth image.
    const std::string ab = pgm16(f.images->ab, rays.width, rays.height);
    const std::string depth = pgm16(f.images->depth, rays.width, rays.height);
    if (folder) {
      write_file(dir / name / (ts + "_ab.pgm"), ab);
      write_file(dir / name / (ts + ".pgm"), depth);
    }
    if (tw) {
      tw->add(ts + "_ab.pgm", ab);
      tw->add(ts + ".pgm", depth);
    }
  }
  if (tw) tw->close();
}

}  // namespace cellmap::sim
