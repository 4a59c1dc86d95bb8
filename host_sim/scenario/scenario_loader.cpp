#include "host_sim/scenario/scenario_loader.hpp"
#include "host_sim/scenario/scenario_table.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "host_sim/common/format.hpp"
#include "host_sim/scenario/scenario_schema.hpp"

namespace rocket::sim {
namespace {

struct Position {
  int line = 0;
  int column = 0;
};

Position position_of(const toml::node& node) {
  const auto& begin = node.source().begin;
  return Position{static_cast<int>(begin.line), static_cast<int>(begin.column)};
}

// Position of a key in the file (falls back to its value's position).
Position key_position(const toml::key& key, const toml::node& value) {
  const auto& begin = key.source().begin;
  if (begin.line == 0) {
    return position_of(value);
  }
  return Position{static_cast<int>(begin.line), static_cast<int>(begin.column)};
}

// "integer 3", "string \"abc\"", "table", ... for messages.
std::string describe(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "string \"" + std::string(node.as_string()->get()) + "\"";
    case toml::node_type::integer: return "integer " + std::to_string(node.as_integer()->get());
    case toml::node_type::floating_point: return "float " + format_double(node.as_floating_point()->get());
    case toml::node_type::boolean: return node.as_boolean()->get() ? "boolean true" : "boolean false";
    case toml::node_type::array: return "array of length " + std::to_string(node.as_array()->size());
    case toml::node_type::table: return "table";
    case toml::node_type::date: return "date";
    case toml::node_type::time: return "time";
    case toml::node_type::date_time: return "date-time";
    case toml::node_type::none: return "nothing";
  }
  return "unknown";
}

// Edit distance, for "did you mean" hints.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0U : 1U;
      row[j] = std::min({row[j] + 1U, row[j - 1] + 1U, diag + cost});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string join_key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

class Loader {
 public:
  Loader(const toml::table& root, std::string source) : root_(root), source_(std::move(source)) {
    tables_.insert("");
    leaves_.insert("name");
    Scenario probe;
    visit_sections(probe, [this](const char* section, auto& cfg) {
      std::string path;
      std::stringstream parts(section);
      std::string part;
      while (std::getline(parts, part, '.')) {
        path = join_key(path, part);
        tables_.insert(path);
      }
      visit_fields(cfg, [this, section](const char* key, auto&, const Bounds&) {
        leaves_.insert(std::string(section) + "." + key);
      });
    });
  }

  Scenario run(const Scenario& base) {
    check_structure();
    Scenario s = base;
    if (const toml::node* name = root_.get("name")) {
      if (!name->is_string()) {
        throw_at(*name, ScenarioErrorKind::WrongType, "name", "name must be a string (got " + describe(*name) + ")");
      }
      s.name = name->as_string()->get();
      positions_["name"] = position_of(*name);
    }
    visit_sections(s, [this, &s](const char* section, auto& cfg) {
      const std::string sec = section;
      if (sec == "plant") {
        static_cast<VehicleConfig&>(s.plant) = s.vehicle;
      } else if (sec == "simulation") {
        s.simulation.t_max = s.touchdown.t_max;
      }
      load_section(sec, cfg);
    });
    try {
      validate(s);
    } catch (const ScenarioError& e) {
      const auto it = positions_.find(e.key());
      const Position pos = it == positions_.end() ? Position{} : it->second;
      throw e.located(source_, pos.line, pos.column);
    }
    return s;
  }

 private:
  [[noreturn]] void throw_at(const toml::node& node, ScenarioErrorKind kind, const std::string& key,
                             const std::string& detail) const {
    const Position pos = position_of(node);
    throw ScenarioError(kind, source_, key, pos.line, pos.column, detail);
  }

  // Unknown keys and tables-vs-values, reported at the first offending position in the file.
  void check_structure() const {
    std::optional<ScenarioError> first;
    walk(root_, "", first);
    if (first) {
      throw *first;
    }
  }

  void walk(const toml::table& table, const std::string& prefix, std::optional<ScenarioError>& first) const {
    for (const auto& [k, node] : table) {
      const std::string full = join_key(prefix, std::string(k.str()));
      std::optional<ScenarioError> err;
      const Position pos = key_position(k, node);
      // A quoted key containing '.' is never a schema key.
      const bool dotted = k.str().find('.') != std::string_view::npos;
      const bool known_table = !dotted && tables_.count(full) != 0;
      const bool known_leaf = !dotted && leaves_.count(full) != 0;
      if (node.is_table()) {
        if (known_table) {
          walk(*node.as_table(), full, first);
        } else if (known_leaf) {
          err.emplace(ScenarioErrorKind::WrongType, source_, full, pos.line, pos.column,
                      full + " must be a value, not a table");
        } else {
          err.emplace(ScenarioErrorKind::UnknownKey, source_, full, pos.line, pos.column, unknown(full, prefix));
        }
      } else if (!known_leaf) {
        if (known_table) {
          err.emplace(ScenarioErrorKind::WrongType, source_, full, pos.line, pos.column,
                      full + " must be a table (got " + describe(node) + ")");
        } else {
          err.emplace(ScenarioErrorKind::UnknownKey, source_, full, pos.line, pos.column, unknown(full, prefix));
        }
      }
      if (err &&
          (!first || std::make_pair(err->line(), err->column()) < std::make_pair(first->line(), first->column()))) {
        first = err;
      }
    }
  }

  std::string unknown(const std::string& full, const std::string& prefix) const {
    std::string msg = "unknown key '" + full + "'";
    std::string best;
    std::size_t best_distance = 3;  // suggest only close matches
    for (const auto* set : {&leaves_, &tables_}) {
      for (const auto& candidate : *set) {
        const auto dot = candidate.rfind('.');
        const std::string parent = dot == std::string::npos ? "" : candidate.substr(0, dot);
        if (parent != prefix || candidate.empty()) {
          continue;
        }
        const std::size_t d = edit_distance(full, candidate);
        if (d < best_distance) {
          best_distance = d;
          best = candidate;
        }
      }
    }
    if (!best.empty()) {
      msg += " (did you mean '" + best + "'?)";
    }
    return msg;
  }

  template <class Config>
  void load_section(const std::string& section, Config& cfg) {
    const toml::node* node = root_.at_path(section).node();
    if (node == nullptr) {
      return;
    }
    const toml::table& table = *node->as_table();  // check_structure guarantees a table
    visit_fields(cfg, [this, &section, &table](const char* key, auto& member, const Bounds& b) {
      if (const toml::node* value = table.get(key)) {
        const std::string full = section + "." + key;
        positions_[full] = position_of(*value);
        read(full, *value, member, b);
      }
    });
    if constexpr (std::is_same_v<Config, FormulationConfig>) {
      // Giving a constraint's value key enables it, unless its flag is given explicitly.
      for (const EnablingKey& ek : kEnablingKeys) {
        if (table.get(ek.value_key) != nullptr && table.get(ek.flag_key) == nullptr) {
          visit_fields(cfg, [&ek](const char* key, auto& member, const Bounds&) {
            if constexpr (std::is_same_v<std::decay_t<decltype(member)>, bool>) {
              if (std::string(key) == ek.flag_key) {
                member = true;
              }
            }
          });
        }
      }
    }
  }

  double read_number(const std::string& key, const toml::node& node) const {
    if (const auto* f = node.as_floating_point()) {
      return f->get();
    }
    if (const auto* i = node.as_integer()) {
      return static_cast<double>(i->get());
    }
    throw_at(node, ScenarioErrorKind::WrongType, key, key + " must be a number (got " + describe(node) + ")");
  }

  void read(const std::string& key, const toml::node& node, double& out, const Bounds&) const {
    out = read_number(key, node);
  }

  void read(const std::string& key, const toml::node& node, bool& out, const Bounds&) const {
    const auto* b = node.as_boolean();
    if (b == nullptr) {
      throw_at(node, ScenarioErrorKind::WrongType, key, key + " must be a boolean (got " + describe(node) + ")");
    }
    out = b->get();
  }

  std::int64_t read_integer(const std::string& key, const toml::node& node, const Bounds& b) const {
    const auto* i = node.as_integer();
    if (i == nullptr) {
      throw_at(node, ScenarioErrorKind::WrongType, key, key + " must be an integer (got " + describe(node) + ")");
    }
    const std::int64_t v = i->get();
    if (!b.contains(static_cast<double>(v))) {
      throw_at(node, ScenarioErrorKind::OutOfRange, key,
               key + " must be " + b.describe() + " (got " + std::to_string(v) + ")");
    }
    return v;
  }

  void read(const std::string& key, const toml::node& node, std::int64_t& out, const Bounds& b) const {
    out = read_integer(key, node, b);
  }

  void read(const std::string& key, const toml::node& node, int& out, const Bounds& b) const {
    const std::int64_t v = read_integer(key, node, b);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      throw_at(node, ScenarioErrorKind::OutOfRange, key, key + " is too large (got " + std::to_string(v) + ")");
    }
    out = static_cast<int>(v);
  }

  template <int N>
  void read(const std::string& key, const toml::node& node, Eigen::Matrix<double, N, 1>& out, const Bounds&) {
    const auto* arr = node.as_array();
    if (arr == nullptr) {
      throw_at(node, ScenarioErrorKind::WrongType, key,
               key + " must be an array of " + std::to_string(N) + " numbers (got " + describe(node) + ")");
    }
    if (arr->size() != static_cast<std::size_t>(N)) {
      throw_at(node, ScenarioErrorKind::WrongLength, key,
               key + " must have " + std::to_string(N) + " elements (got " + std::to_string(arr->size()) + ")");
    }
    for (int i = 0; i < N; ++i) {
      const toml::node& element = *arr->get(static_cast<std::size_t>(i));
      out(i) = read_number(key + "[" + std::to_string(i) + "]", element);
      positions_[key + "[" + std::to_string(i) + "]"] = position_of(element);
    }
  }

  const toml::table& root_;
  std::string source_;
  std::set<std::string> tables_;
  std::set<std::string> leaves_;
  std::map<std::string, Position> positions_;
};

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& source, const Scenario& base) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw ScenarioError(ScenarioErrorKind::Syntax, source, "", static_cast<int>(begin.line),
                        static_cast<int>(begin.column), "TOML syntax error: " + std::string(e.description()));
  }
  Loader loader(root, source);
  return loader.run(base);
}

Scenario parse_scenario_table(const toml::table& root, const std::string& source, const Scenario& base) {
  Loader loader(root, source);
  return loader.run(base);
}

Scenario parse_scenario(std::string_view text, const std::string& source) {
  return parse_scenario(text, source, reference_scenario());
}

Scenario load_scenario(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError(ScenarioErrorKind::Io, path, "", 0, 0, "cannot read scenario file: is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ScenarioError(ScenarioErrorKind::Io, path, "", 0, 0,
                        std::string("cannot open scenario file: ") + std::strerror(errno));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    throw ScenarioError(ScenarioErrorKind::Io, path, "", 0, 0, "cannot read scenario file");
  }
  return parse_scenario(buffer.str(), path);
}

}  // namespace rocket::sim
