#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>

#include "cloud_format.hpp"
#include "file_buffer.hpp"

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

bool offered(const CloudFormat& f, bool writable) { return !writable || f.write; }

std::vector<const CloudFormat*> offered_formats(bool writable) {
  std::vector<const CloudFormat*> out;
  for (const auto& f : cloud_formats())
    if (offered(f, writable)) out.push_back(&f);
  return out;
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

// "a, b or c"
std::string join(const std::vector<std::string>& parts, const char* separator, const char* last_separator) {
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i)
    s += (i == 0 ? "" : i + 1 == parts.size() ? last_separator : separator) + parts[i];
  return s;
}

std::string file_head(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char buf[64];
  in.read(buf, sizeof buf);
  return std::string(buf, static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
}

}  // namespace

const CloudFormat* find_cloud_format(const std::string& name) {
  for (const auto& f : cloud_formats())
    if (name == f.name) return &f;
  return nullptr;
}

std::vector<std::string> cloud_format_choices(bool writable) {
  std::vector<std::string> out = {"auto"};
  for (const CloudFormat* f : offered_formats(writable)) out.push_back(f->name);
  return out;
}

const CloudFormat* resolve_cloud_format(const std::filesystem::path& path, const std::string& format, bool writable,
                                        bool sniff_head) {
  const auto formats = offered_formats(writable);
  if (format != "auto") {
    for (const CloudFormat* f : formats)
      if (format == f->name) return f;
    return nullptr;
  }
  const std::string e = extension_of(path);
  for (const CloudFormat* f : formats)
    if (std::find(f->extensions.begin(), f->extensions.end(), e) != f->extensions.end()) return f;
  if (!sniff_head) return nullptr;
  const std::string head = file_head(path);
  for (const CloudFormat* f : formats)
    if (f->sniff && f->sniff(head)) return f;
  return nullptr;
}

std::string cloud_format_names(bool writable, const char* last_separator) {
  std::vector<std::string> names;
  for (const CloudFormat* f : offered_formats(writable)) names.push_back(upper(f->name));
  return join(names, ", ", last_separator);
}

std::string cloud_format_extensions(bool writable) {
  std::vector<std::string> exts;
  for (const CloudFormat* f : offered_formats(writable)) exts.push_back("." + f->extensions.front());
  return join(exts, ", ", ", ");
}

std::string cloud_reader_description() {
  std::vector<std::string> reads;
  for (const auto& f : cloud_formats()) reads.push_back(f.reads);
  return join(reads, ", ", " and ") +
         ". Normals and colours are kept when the file has them. Organized clouds' NaN points are dropped and "
         "counted, or refused.";
}

std::string cloud_auto_doc() {
  std::vector<std::string> aliases, signed_formats;
  for (const auto& f : cloud_formats()) {
    std::vector<std::string> others;
    for (std::size_t i = 1; i < f.extensions.size(); ++i) others.push_back("." + f.extensions[i]);
    if (!others.empty()) aliases.push_back(join(others, "/", "/") + " read as " + f.name);
    if (f.sniff) signed_formats.push_back(upper(f.name));
  }
  std::string doc = "file format; auto: by extension";
  if (!aliases.empty()) doc += " (" + join(aliases, "; ", "; ") + ")";
  if (!signed_formats.empty()) doc += ", else by the file's first bytes (" + join(signed_formats, ", ", ", ") + ")";
  return doc;
}

std::string cloud_writer_description() {
  std::vector<std::string> writes;
  for (const CloudFormat* f : offered_formats(true)) writes.push_back(f->writes);
  return "Normals and colours are written when the cloud has them and the format holds them: " +
         join(writes, "; ", "; ") + ". The file appears only when the whole run succeeds.";
}

std::string cloud_encodings_doc() {
  std::vector<std::string> with, without;
  for (const CloudFormat* f : offered_formats(true)) {
    if (f->encodings.empty())
      without.push_back(upper(f->name));
    else
      with.push_back(upper(f->name) + ": " + f->encodings_doc);
  }
  std::string doc = join(with, "; ", "; ");
  if (!without.empty()) doc += "; not read for " + join(without, ", ", " or ");
  return doc;
}

std::vector<std::string> cloud_encodings() {
  std::vector<std::string> out;
  for (const CloudFormat* f : offered_formats(true))
    for (const auto& e : f->encodings)
      if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
  return out;
}

std::string cloud_encoding_refusal(const CloudFormat& f, const std::string& encoding) {
  if (std::find(f.encodings.begin(), f.encodings.end(), encoding) != f.encodings.end()) return "";
  return upper(f.name) + " has no " + encoding + " encoding; use " + join(f.encodings, ", ", " or ");
}

std::string cloud_format_metric(const CloudReadResult& r) {
  const CloudFormat* f = find_cloud_format(r.file_type);
  return r.encoding == "ascii" && !(f && f->declares_encoding) ? r.file_type : r.encoding;
}

CloudReadResult read_cloud_file(const std::filesystem::path& path, const std::string& format,
                                const CloudReadOptions& options) {
  if (const CloudFormat* f = resolve_cloud_format(path, format, false, true)) return f->read(path, options);
  if (format != "auto") fail(path.string(), fmt::format("unknown cloud format '{}'", format));
  const std::string e = extension_of(path);
  fail(path.string(), fmt::format("cannot tell the format from the extension '{}' (known: {}); set `format`",
                                  e.empty() ? std::string("none") : "." + e, cloud_format_extensions(false)));
}

void write_cloud_file(const PointCloud& cloud, const std::filesystem::path& path, const std::string& format,
                      const std::string& encoding, const std::filesystem::path& format_hint) {
  const std::filesystem::path& named = format_hint.empty() ? path : format_hint;
  if (const CloudFormat* f = resolve_cloud_format(named, format, true)) return f->write(cloud, path, encoding);
  if (format != "auto") {
    std::vector<std::string> names = cloud_format_choices(true);
    names.erase(names.begin());
    fail(path.string(), fmt::format("cannot write clouds as '{}' ({})", format, join(names, ", ", ", ")));
  }
  const std::string e = extension_of(named);
  fail(named.string(), fmt::format("cannot tell the format from the extension '{}' (known: {}); set `format`",
                                  e.empty() ? std::string("none") : "." + e, cloud_format_extensions(true)));
}

}  // namespace cellmap::io
