#pragma once
// The one strict YAML reader of the project. Every message it raises has the form
//   file:line:column: message (value 'x')
// (1-based line and column; "file: message" when the node has no position), so that a
// user can jump to the offending value from any error of any input file.

#include <yaml-cpp/yaml.h>

#include "common/option_error.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mjr {

/// The error a YamlReader raises unless it was given another one.
class YamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line:column" (1-based) of a mark, or "file" when it is null.
std::string WhereFromMark(const std::string& file, const YAML::Mark& mark);

/// The text of a node for messages: its scalar, or "<map>" / "<sequence>" / "<null>".
std::string NodeText(const YAML::Node& node);

class YamlMap;

/// Reads the values of one file strictly. Values are checked in the file's terms, so each
/// message points at the line of the bad value and quotes it.
class YamlReader {
 public:
  /// `raise` turns a finished message into the caller's exception; it must throw.
  using Raise = std::function<void(const std::string& message)>;

  /// Raises YamlError.
  explicit YamlReader(std::string file);
  YamlReader(std::string file, Raise raise);
  /// A reader raising exception type E (constructible from a string).
  template <typename E>
  static YamlReader Throwing(std::string file) {
    return YamlReader(std::move(file), [](const std::string& m) { throw E(m); });
  }

  const std::string& file() const { return file_; }

  /// Throws with the node's position and text: "where: message (value 'x')".
  [[noreturn]] void Fail(const YAML::Node& n, const std::string& message) const;
  /// Throws with a position and no value.
  [[noreturn]] void FailAt(const YAML::Mark& mark, const std::string& message) const;
  /// Fail(n, message) unless `ok`: checks a value in the file's terms.
  void Require(bool ok, const YAML::Node& n, const std::string& message) const {
    if (!ok) Fail(n, message);
  }
  /// "file:line:column" of a node, or "file" when it has no position.
  std::string Where(const YAML::Node& n) const;

  /// Parses YAML text, turning syntax errors into this reader's error with line:column.
  YAML::Node Parse(const std::string& text) const;
  /// Reads and parses the file itself. `what` names it in a read failure ("world template").
  YAML::Node Load(const std::string& what) const;

  /// Requires a map whose keys are all in `allowed` (no duplicates) and include all of
  /// `required`; `what` names it in messages.
  void CheckMap(const YAML::Node& n, const std::set<std::string>& allowed,
                const std::set<std::string>& required, const std::string& what) const;
  /// CheckMap, then keyed access to the map. A null node reads as an empty map.
  YamlMap Map(const YAML::Node& n, const std::string& what, const std::set<std::string>& allowed,
              const std::set<std::string>& required = {}) const;

  // Typed scalars. `key`, when given, starts the message ("key: expected a number").
  std::string String(const YAML::Node& n, std::string_view key = {}) const;  ///< non-empty
  double Double(const YAML::Node& n, std::string_view key = {}) const;       ///< finite
  /// A finite number in [lo, hi].
  double DoubleIn(const YAML::Node& n, double lo, double hi, std::string_view key = {}) const;
  int64_t Int(const YAML::Node& n, std::string_view key = {}) const;
  /// An integer in [lo, hi].
  int64_t IntIn(const YAML::Node& n, int64_t lo, int64_t hi, std::string_view key = {}) const;
  uint64_t Uint64(const YAML::Node& n, std::string_view key = {}) const;
  bool Bool(const YAML::Node& n, std::string_view key = {}) const;  ///< true or false
  std::vector<std::string> Strings(const YAML::Node& n,
                                   std::string_view key = {}) const;  ///< non-empty list
  /// [lo, hi] with lo <= hi, or a single number (lo = hi).
  std::pair<double, double> Range(const YAML::Node& n, std::string_view key = {}) const;

 private:
  std::string file_;
  Raise raise_;
};

/// A checked map of one file: values by key, with defaults for keys not given (absent or
/// null). Holds a reference to its reader, which must outlive it.
class YamlMap {
 public:
  YamlMap(const YamlReader& reader, YAML::Node node, std::string what)
      : reader_(reader), node_(std::move(node)), what_(std::move(what)) {}

  const YamlReader& reader() const { return reader_; }
  const YAML::Node& node() const { return node_; }
  /// True when `key` is given with a non-null value.
  bool Has(const std::string& key) const;
  /// The value of `key` (undefined when absent).
  YAML::Node operator[](const std::string& key) const { return node_[key]; }

  double Double(const std::string& key, double fallback, double lo, double hi) const;
  /// A finite number, unchecked beyond that (for options with their own Validate()).
  double Double(const std::string& key, double fallback) const;
  int Int(const std::string& key, int fallback, int lo, int hi) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key, const std::string& fallback) const;

  /// Runs `validate` (an options struct's Validate()); an OptionError it throws becomes this
  /// reader's error at the offending key's value: "file:l:c: field: must be ... (value 'x')".
  template <typename F>
  void Validate(F&& validate) const {
    try {
      validate();
    } catch (const OptionError& e) {
      const YAML::Node n = node_[e.field()];
      reader_.Fail(n.IsDefined() ? n : node_, e.field() + ": " + e.requirement());
    }
  }

 private:
  const YamlReader& reader_;
  YAML::Node node_;
  std::string what_;
};

}  // namespace mjr
