#pragma once
#include <filesystem>
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::io {

class ReadCloud final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadCloud(const Params& p);
  void run(Context& ctx) override;

 private:
  std::filesystem::path path_;
  std::string format_, frame_;
  bool drop_nan_ = true;
  bool allow_empty_ = false;
};

class WriteCloud final : public Node {
 public:
  static NodeSpec spec();
  explicit WriteCloud(const Params& p);
  void run(Context& ctx) override;

 private:
  std::filesystem::path path_;
  std::string format_, encoding_;
};

class ReadMesh final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadMesh(const Params& p);
  void run(Context& ctx) override;

 private:
  std::filesystem::path path_;
  std::string format_, frame_;
};

class WriteMesh final : public Node {
 public:
  static NodeSpec spec();
  explicit WriteMesh(const Params& p);
  void run(Context& ctx) override;

 private:
  std::filesystem::path path_;
  std::string format_, encoding_;
};

class ReadOctomap final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadOctomap(const Params& p);
  void run(Context& ctx) override;

 private:
  std::filesystem::path path_;
  std::string format_, frame_;
};

class WriteOctomap final : public Node {
 public:
  static NodeSpec spec();
  explicit WriteOctomap(const Params& p);
  void run(Context& ctx) override;

 private:
  std::filesystem::path path_;
  std::string format_;
};

class CloudStatsNode final : public Node {
 public:
  static NodeSpec spec();
  explicit CloudStatsNode(const Params& p);
  void run(Context& ctx) override;
};

}  // namespace cellmap::io
