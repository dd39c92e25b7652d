#pragma once
#include <stdexcept>
#include <string>

namespace cellmap {

// A place in a text file; line and column are 1-based, 0 means unknown.
struct Location {
  std::string file;
  int line = 0;
  int column = 0;
  bool known() const { return !file.empty(); }
  std::string str() const;  // "file:line:col", "file:line", "file" or ""
};

// Every failure a user can act on is an Error: its message is one line that names the file, frame or field.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  Error(Location where, const std::string& message)
      : std::runtime_error(message), where_(std::move(where)) {}
  const Location& where() const { return where_; }

 private:
  Location where_;
};

// Thrown by a node's constructor or Params::get so the engine can point at the parameter's line in the graph.
class ParamError : public Error {
 public:
  ParamError(std::string param, const std::string& message)
      : Error(message), param_(std::move(param)) {}
  const std::string& param() const { return param_; }

 private:
  std::string param_;
};

// Thrown by Context when the user interrupted the run.
class Cancelled : public Error {
 public:
  Cancelled() : Error("interrupted") {}
};

}  // namespace cellmap
