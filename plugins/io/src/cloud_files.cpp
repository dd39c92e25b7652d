#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "cloud_builder.hpp"
#include "formats.hpp"
#include "obj_reader.hpp"

namespace cellmap::io {

std::string extension_of(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  if (!e.empty() && e[0] == '.') e.erase(0, 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::string resolve_format(const std::filesystem::path& path, const std::string& format,
                           std::initializer_list<const char*> known) {
  const std::string f = format == "auto" ? extension_of(path) : format;
  for (const char* k : known)
    if (f == k) return f;
  return "";
}

namespace {

std::string resolve(const std::filesystem::path& path, const std::string& format,
                    std::initializer_list<const char*> known) {
  if (format != "auto") return format;
  const std::string e = extension_of(path);
  for (const char* k : known)
    if (e == k) return e;
  if (e == "txt" || e == "pts" || e == "asc") return "xyz";
  std::string list;
  for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + "." + k;
  fail(path.string(), fmt::format("cannot tell the format from the extension '{}' (known: {}); set `format`",
                                  e.empty() ? std::string("none") : "." + e, list));
}

CloudReadResult stl_as_cloud(const std::filesystem::path& path, const CloudReadOptions& opt) {
  const MeshReadResult m = read_stl(path);
  CloudBuilder b(path.string(), opt, false, false, m.mesh->vertices.size());
  std::size_t i = 0;
  for (const auto& v : m.mesh->vertices) b.keep(v.x(), v.y(), v.z(), i++, 0);
  return b.finish("stl", m.encoding);
}

}  // namespace

CloudReadResult read_cloud_file(const std::filesystem::path& path, const std::string& format,
                                const CloudReadOptions& options) {
  const std::string f = resolve(path, format, {"pcd", "ply", "xyz", "obj", "stl", "e57"});
  if (f == "pcd") return read_pcd(path, options);
  if (f == "ply") return read_ply_cloud(path, options);
  if (f == "xyz") return read_xyz(path, options);
  if (f == "obj") return read_obj_cloud(path, options);
  if (f == "stl") return stl_as_cloud(path, options);
  if (f == "e57") return read_e57(path, options);
  fail(path.string(), fmt::format("unknown cloud format '{}'", f));
}

void write_cloud_file(const PointCloud& cloud, const std::filesystem::path& path, const std::string& format,
                      const std::string& encoding, const std::filesystem::path& format_hint) {
  const std::string f = resolve(format_hint.empty() ? path : format_hint, format, {"pcd", "ply", "xyz"});
  if (f == "pcd") return write_pcd(cloud, path, encoding);
  if (f == "ply") return write_ply_cloud(cloud, path, encoding == "binary_compressed" ? "binary" : encoding);
  if (f == "xyz") return write_xyz(cloud, path);
  fail(path.string(), fmt::format("cannot write clouds as '{}' (pcd, ply, xyz)", f));
}

}  // namespace cellmap::io
