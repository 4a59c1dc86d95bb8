// Typed error for scenario files and scenario values. what() is one line naming the file and the full key.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace rocket::sim {

enum class ScenarioErrorKind : std::uint8_t {
  Io,                   // file cannot be read
  Syntax,               // TOML syntax error
  UnknownKey,           // key or table not in the schema
  WrongType,            // e.g. a string where a number is expected
  WrongLength,          // array with the wrong number of elements
  NonFinite,            // inf / nan
  OutOfRange,           // value outside its allowed range
  CompileTimeMismatch,  // horizon / substeps differ from the compiled sizes
};

const char* to_string(ScenarioErrorKind kind);

class ScenarioError : public std::runtime_error {
 public:
  // file may be empty (value not from a file); line/column are 1-based, 0 when unknown.
  // detail is the message without location, e.g. "vehicle.mass must be > 0 (got -3)".
  ScenarioError(ScenarioErrorKind kind, std::string file, std::string key, int line, int column, std::string detail);

  ScenarioErrorKind kind() const noexcept { return kind_; }
  const std::string& file() const noexcept { return file_; }
  // Full dotted key ("vehicle.mass", "initial.state[2]"); empty for syntax and I/O errors.
  const std::string& key() const noexcept { return key_; }
  int line() const noexcept { return line_; }
  int column() const noexcept { return column_; }
  const std::string& detail() const noexcept { return detail_; }

  // Same error, located in `file` at line:column (0 = unknown).
  ScenarioError located(const std::string& file, int line, int column) const;

 private:
  static std::string compose(const std::string& file, int line, int column, const std::string& detail);

  ScenarioErrorKind kind_;
  std::string file_;
  std::string key_;
  int line_;
  int column_;
  std::string detail_;
};

}  // namespace rocket::sim
