#include "common/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/file_io.h"

namespace mjr {
namespace {

std::string Prefix(std::string_view key) { return key.empty() ? "" : std::string(key) + ": "; }

std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::string WhereFromMark(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string NodeText(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "<null>";
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "<sequence>";
  return "<map>";
}

YamlReader::YamlReader(std::string file)
    : YamlReader(std::move(file), [](const std::string& m) { throw YamlError(m); }) {}

YamlReader::YamlReader(std::string file, Raise raise)
    : file_(std::move(file)), raise_(std::move(raise)) {}

void YamlReader::FailAt(const YAML::Mark& mark, const std::string& message) const {
  raise_(WhereFromMark(file_, mark) + ": " + message);
  throw YamlError(WhereFromMark(file_, mark) + ": " + message);  // a Raise that returned
}

void YamlReader::Fail(const YAML::Node& n, const std::string& message) const {
  FailAt(n.IsDefined() ? n.Mark() : YAML::Mark::null_mark(),
         message + " (value '" + NodeText(n) + "')");
}

std::string YamlReader::Where(const YAML::Node& n) const {
  return WhereFromMark(file_, n.IsDefined() ? n.Mark() : YAML::Mark::null_mark());
}

YAML::Node YamlReader::Parse(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    FailAt(e.mark, "YAML syntax error: " + e.msg);
  }
}

YAML::Node YamlReader::Load(const std::string& what) const {
  std::string why;
  const std::optional<std::string> text = TryReadFile(file_, &why);
  if (!text) FailAt(YAML::Mark::null_mark(), "cannot read " + what + " (" + why + ")");
  return Parse(*text);
}

void YamlReader::CheckMap(const YAML::Node& n, const std::set<std::string>& allowed,
                          const std::set<std::string>& required, const std::string& what) const {
  if (!n.IsMap()) Fail(n, what + " must be a map");
  std::set<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) Fail(key, what + ": keys must be plain names");
    const std::string k = key.Scalar();
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(key, what + ": unknown key '" + k + "' (allowed: " + list + ")");
    }
    if (!seen.insert(k).second) Fail(key, what + ": duplicate key '" + k + "'");
  }
  for (const auto& r : required) {
    if (!seen.count(r)) FailAt(n.Mark(), what + ": missing required key '" + r + "'");
  }
}

YamlMap YamlReader::Map(const YAML::Node& n, const std::string& what,
                        const std::set<std::string>& allowed,
                        const std::set<std::string>& required) const {
  if (n.IsDefined() && n.IsNull() && required.empty())
    return YamlMap(*this, YAML::Node(YAML::NodeType::Map), what);
  CheckMap(n, allowed, required, what);
  return YamlMap(*this, n, what);
}

std::string YamlReader::String(const YAML::Node& n, std::string_view key) const {
  if (!n.IsScalar() || n.Scalar().empty()) Fail(n, Prefix(key) + "expected a non-empty string");
  return n.Scalar();
}

double YamlReader::Double(const YAML::Node& n, std::string_view key) const {
  if (!n.IsScalar()) Fail(n, Prefix(key) + "expected a number");
  const std::string& s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
    Fail(n, Prefix(key) + "expected a finite number");
  }
  return v;
}

double YamlReader::DoubleIn(const YAML::Node& n, double lo, double hi, std::string_view key) const {
  const double v = Double(n, key);
  if (v < lo || v > hi) Fail(n, Prefix(key) + "must be within [" + Num(lo) + ", " + Num(hi) + "]");
  return v;
}

int64_t YamlReader::Int(const YAML::Node& n, std::string_view key) const {
  if (!n.IsScalar()) Fail(n, Prefix(key) + "expected an integer");
  const std::string& s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    Fail(n, Prefix(key) + "expected an integer");
  return v;
}

int64_t YamlReader::IntIn(const YAML::Node& n, int64_t lo, int64_t hi, std::string_view key) const {
  const int64_t v = Int(n, key);
  if (v < lo || v > hi) {
    Fail(n,
         Prefix(key) + "must be within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

uint64_t YamlReader::Uint64(const YAML::Node& n, std::string_view key) const {
  if (!n.IsScalar()) Fail(n, Prefix(key) + "expected an unsigned integer");
  const std::string& s = n.Scalar();
  if (s.empty() || s.size() > 20 ||
      !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    Fail(n, Prefix(key) + "expected an unsigned integer");
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (errno == ERANGE)
    Fail(n, Prefix(key) + "unsigned integer out of range (at most 18446744073709551615)");
  return v;
}

bool YamlReader::Bool(const YAML::Node& n, std::string_view key) const {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
    Fail(n, Prefix(key) + "expected true or false");
  return v;
}

std::vector<std::string> YamlReader::Strings(const YAML::Node& n, std::string_view key) const {
  if (!n.IsSequence() || n.size() == 0) Fail(n, Prefix(key) + "expected a non-empty list of names");
  std::vector<std::string> out;
  for (const auto& e : n) out.push_back(String(e, key));
  return out;
}

std::pair<double, double> YamlReader::Range(const YAML::Node& n, std::string_view key) const {
  if (n.IsScalar()) {
    const double v = Double(n, key);
    return {v, v};
  }
  if (!n.IsSequence() || n.size() != 2) Fail(n, Prefix(key) + "expected [lo, hi]");
  const double lo = Double(n[0], key), hi = Double(n[1], key);
  if (lo > hi) Fail(n[1], Prefix(key) + "range [lo, hi] needs lo <= hi");
  return {lo, hi};
}

bool YamlMap::Has(const std::string& key) const {
  return node_[key].IsDefined() && !node_[key].IsNull();
}

double YamlMap::Double(const std::string& key, double fallback, double lo, double hi) const {
  if (!Has(key)) return fallback;
  return reader_.DoubleIn(node_[key], lo, hi, key);
}

double YamlMap::Double(const std::string& key, double fallback) const {
  if (!Has(key)) return fallback;
  return reader_.Double(node_[key], key);
}

int YamlMap::Int(const std::string& key, int fallback, int lo, int hi) const {
  if (!Has(key)) return fallback;
  return static_cast<int>(reader_.IntIn(node_[key], lo, hi, key));
}

bool YamlMap::Bool(const std::string& key, bool fallback) const {
  if (!Has(key)) return fallback;
  return reader_.Bool(node_[key], key);
}

std::string YamlMap::String(const std::string& key, const std::string& fallback) const {
  if (!Has(key)) return fallback;
  return reader_.String(node_[key], key);
}

}  // namespace mjr
