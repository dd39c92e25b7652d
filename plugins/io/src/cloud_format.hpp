#pragma once
// The cloud formats as one table (cloud_formats.cpp): io.read_cloud's and io.write_cloud's `format` choices, their
// summaries and descriptions, how `format: auto` tells a file's format, and read_cloud_file / write_cloud_file's
// dispatch are all made from its entries, so a format is added by adding its entry.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "formats.hpp"

namespace cellmap::io {

struct CloudFormat {
  using Reader = CloudReadResult (*)(const std::filesystem::path&, const CloudReadOptions&);
  using Writer = void (*)(const PointCloud&, const std::filesystem::path&, const std::string& encoding);

  const char* name;                     // the `format` value and the file_type metric, lower case: "pcd"
  std::vector<std::string> extensions;  // what `format: auto` takes for this format; the first is its own
  // For `format: auto` when no format has the file's extension: true when the file's first bytes are this
  // format's (nullptr: the format has no signature to tell it by).
  bool (*sniff)(std::string_view head);
  const char* reads;  // what is read, a phrase of io.read_cloud's description
  Reader read;
  // The file names its encoding (PCD's DATA, PLY's format line), so the `format` metric names it even when it
  // is ascii; for the others an ascii file's metric is the format's name.
  bool declares_encoding = false;

  // Writing, where the format has a writer (write == nullptr: read only).
  Writer write = nullptr;
  std::vector<std::string> encodings = {};  // what `encoding` may be; empty: the format has none (not read)
  const char* encodings_doc = nullptr;      // the encodings in words: "binary (little endian) or ascii"
  const char* writes = nullptr;             // what is written, a phrase of io.write_cloud's description
};

// Every format, in the order the nodes list them.
const std::vector<CloudFormat>& cloud_formats();

// The entry of `name` ("pcd"), nullptr when there is none.
const CloudFormat* find_cloud_format(const std::string& name);

// What the `format` parameters offer: "auto", then the formats that read (or, `writable`, that write).
std::vector<std::string> cloud_format_choices(bool writable);

// The entry `format` names, or for "auto" the one of the path's extension (nullptr when none has it; for reading,
// `sniff_head` then asks each format's signature about the file's first bytes).
const CloudFormat* resolve_cloud_format(const std::filesystem::path& path, const std::string& format, bool writable,
                                        bool sniff_head = false);

// The formats' names in capitals, "PCD, PLY or XYZ"; their own extensions, ".pcd, .ply, .xyz".
std::string cloud_format_names(bool writable, const char* last_separator = " or ");
std::string cloud_format_extensions(bool writable);

// The nodes' generated texts.
std::string cloud_reader_description();   // io.read_cloud's describe()
std::string cloud_auto_doc();             // io.read_cloud `format`'s doc
std::string cloud_writer_description();   // io.write_cloud's describe()
std::string cloud_encodings_doc();        // io.write_cloud `encoding`'s doc
std::vector<std::string> cloud_encodings();  // every writer's encodings, in order of first appearance

// "" when `f` writes `encoding`, else why not: "PLY has no binary_compressed encoding; use binary or ascii".
std::string cloud_encoding_refusal(const CloudFormat& f, const std::string& encoding);

// The `format` metric of a read: the encoding, or for an ascii file of a format that declares none its name.
std::string cloud_format_metric(const CloudReadResult& r);

}  // namespace cellmap::io
