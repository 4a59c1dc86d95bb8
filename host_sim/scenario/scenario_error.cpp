#include "host_sim/scenario/scenario_error.hpp"

#include <string>
#include <utility>

namespace rocket::sim {

const char* to_string(ScenarioErrorKind kind) {
  switch (kind) {
    case ScenarioErrorKind::Io: return "io";
    case ScenarioErrorKind::Syntax: return "syntax";
    case ScenarioErrorKind::UnknownKey: return "unknown_key";
    case ScenarioErrorKind::WrongType: return "wrong_type";
    case ScenarioErrorKind::WrongLength: return "wrong_length";
    case ScenarioErrorKind::NonFinite: return "non_finite";
    case ScenarioErrorKind::OutOfRange: return "out_of_range";
    case ScenarioErrorKind::CompileTimeMismatch: return "compile_time_mismatch";
  }
  return "unknown";
}

namespace {

// Messages are one line: line breaks of library texts (toml++'s syntax errors) become "; ".
std::string one_line(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\r' || s[i] == '\n') {
      while (i + 1 < s.size() && (s[i + 1] == '\r' || s[i + 1] == '\n')) {
        ++i;
      }
      if (i + 1 < s.size()) {
        out += "; ";
      }
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

ScenarioError::ScenarioError(ScenarioErrorKind kind, std::string file, std::string key, int line, int column,
                             std::string detail)
    : std::runtime_error(compose(file, line, column, one_line(detail))),
      kind_(kind),
      file_(std::move(file)),
      key_(std::move(key)),
      line_(line),
      column_(column),
      detail_(one_line(detail)) {}

ScenarioError ScenarioError::located(const std::string& file, int line, int column) const {
  return ScenarioError(kind_, file, key_, line, column, detail_);
}

std::string ScenarioError::compose(const std::string& file, int line, int column, const std::string& detail) {
  if (file.empty()) {
    return detail;
  }
  std::string out = file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) {
      out += ":" + std::to_string(column);
    }
  }
  out += ": ";
  out += detail;
  return out;
}

}  // namespace rocket::sim
