#include "run/expectations.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace mjr::run {
namespace {

/// How a key is measured.
enum class Measure { kFound, kMedianError, kFalseReports, kRangeRatio, kRealTime, kCollisions };

struct KeySpec {
  Measure measure;
  bool per_sensor;
  bool at_least;
  bool integer;        // counts: whole numbers only
  const char* family;  // the objects family of kFound / kMedianError
};

const std::map<std::string, KeySpec>& Keys() {
  static const std::map<std::string, KeySpec> keys = {
      {"victims_found", {Measure::kFound, true, true, true, "victims"}},
      {"hands_found", {Measure::kFound, true, true, true, "hands"}},
      {"chairs_found", {Measure::kFound, true, true, true, "chairs"}},
      {"plants_found", {Measure::kFound, true, true, true, "plants"}},
      {"median_error_m", {Measure::kMedianError, true, false, false, "victims"}},
      {"false_reports", {Measure::kFalseReports, true, false, true, ""}},
      {"range_ratio", {Measure::kRangeRatio, false, true, false, ""}},
      {"real_time_factor", {Measure::kRealTime, false, true, false, ""}},
      {"collisions", {Measure::kCollisions, false, false, true, ""}},
  };
  return keys;
}

const char* const kVictimSensors[] = {"vision", "victim_sensor"};
constexpr const char* kAny = "*";  // a per-sensor key given one number, before resolving

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

struct Measured {
  std::optional<double> value;
  std::string why;  // when not measured
};

Measured MeasureOne(const Expectation& e, const nlohmann::ordered_json& summary) {
  const KeySpec& k = Keys().at(e.name);
  const nlohmann::ordered_json objects =
      summary.contains("objects") ? summary["objects"] : nlohmann::ordered_json::object();
  auto family = [&](const std::string& sensor, const std::string& fam) -> const nlohmann::ordered_json* {
    if (!objects.contains(sensor) || !objects[sensor].contains(fam)) return nullptr;
    return &objects[sensor][fam];
  };
  switch (k.measure) {
    case Measure::kFound: {
      if (!objects.contains(e.sensor)) return {std::nullopt, e.sensor + " not mounted in this run"};
      const auto* f = family(e.sensor, k.family);
      return {f ? (*f)["found"].get<double>() : 0.0, ""};
    }
    case Measure::kMedianError: {
      if (!objects.contains(e.sensor)) return {std::nullopt, e.sensor + " not mounted in this run"};
      const auto* f = family(e.sensor, k.family);
      if (!f || (*f)["found"].get<int>() == 0) return {std::nullopt, "no victim found"};
      return {(*f)["median_error_m"].get<double>(), ""};
    }
    case Measure::kFalseReports: {
      if (!objects.contains(e.sensor)) return {std::nullopt, e.sensor + " not mounted in this run"};
      double n = 0;
      for (const auto& [name, f] : objects[e.sensor].items()) n += f["false_reports"].get<double>();
      return {n, ""};
    }
    case Measure::kRangeRatio: {
      const auto* v = family("vision", "victims");
      const auto* s = family("victim_sensor", "victims");
      if (!v || !s) return {std::nullopt, "needs both vision and victim_sensor"};
      if ((*v)["found"].get<int>() == 0) return {std::nullopt, "vision found no victim"};
      if ((*s)["found"].get<int>() == 0) return {std::nullopt, "the VictimSensor found no victim"};
      return {(*v)["median_range_m"].get<double>() / (*s)["median_range_m"].get<double>(), ""};
    }
    case Measure::kRealTime:
      return {summary.value("real_time_factor", 0.0), ""};
    case Measure::kCollisions:
      return {static_cast<double>(summary.contains("collisions") ? summary["collisions"].size() : 0),
              ""};
  }
  return {std::nullopt, "unknown"};
}

}  // namespace

std::string Expectation::Label() const {
  std::string s = name;
  if (!sensor.empty()) s += " (" + sensor + ")";
  return s + (at_least ? " >= " : " <= ") + Number(bound);
}

Expectations Expectations::FromYaml(const YamlReader& reader, const YAML::Node& node) {
  Expectations out;
  if (!node || node.IsNull()) return out;
  std::set<std::string> allowed;
  for (const auto& [name, spec] : Keys()) allowed.insert(name);
  reader.CheckMap(node, allowed, {}, "expectations");
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    const KeySpec& k = Keys().at(name);
    auto read = [&](const YAML::Node& v, const std::string& sensor) {
      Expectation e;
      e.name = name;
      e.sensor = sensor;
      e.at_least = k.at_least;
      e.bound = reader.Double(v, name);
      reader.Require(e.bound >= 0, v, name + " must be at least 0");
      if (k.integer) reader.Require(e.bound == std::floor(e.bound), v, name + " must be a whole number");
      e.where = reader.Where(v);
      e.mark = v.Mark();
      out.items_.push_back(e);
    };
    const YAML::Node& v = entry.second;
    if (!k.per_sensor) {
      reader.Require(v.IsScalar(), v, name + " must be a number");
      read(v, "");
    } else if (v.IsScalar()) {
      read(v, kAny);
    } else {
      reader.Require(v.IsMap(), v,
                     name + " must be a number or a map of sensor: number (vision, victim_sensor)");
      reader.CheckMap(v, {kVictimSensors[0], kVictimSensors[1]}, {}, "expectations." + name);
      for (const auto& s : v) read(s.second, s.first.as<std::string>());
    }
  }
  return out;
}

void Expectations::ResolveSensors(const YamlReader& reader, const std::set<std::string>& sensors) {
  std::vector<Expectation> resolved;
  for (const Expectation& e : items_) {
    if (e.sensor.empty()) {
      if (e.name == "range_ratio" && !(sensors.count("vision") && sensors.count("victim_sensor"))) {
        reader.FailAt(e.mark, "expectation range_ratio needs both the vision and the "
                              "victim_sensor sensors, and the scenario mounts " +
                                  std::string(sensors.count("vision") ? "no victim_sensor"
                                                                      : "no vision sensor"));
      }
      resolved.push_back(e);
    } else if (e.sensor == kAny) {
      bool any = false;
      for (const char* s : kVictimSensors) {
        if (!sensors.count(s)) continue;
        Expectation one = e;
        one.sensor = s;
        resolved.push_back(one);
        any = true;
      }
      if (!any) {
        reader.FailAt(e.mark, "expectation " + e.name +
                                  ": the scenario mounts neither vision nor victim_sensor");
      }
    } else {
      if (!sensors.count(e.sensor)) {
        reader.FailAt(e.mark, "expectation " + e.name + " (" + e.sensor +
                                  "): no robot of the scenario mounts the " + e.sensor + " sensor");
      }
      resolved.push_back(e);
    }
  }
  items_ = std::move(resolved);
}

std::vector<ExpectationResult> Expectations::Check(const nlohmann::ordered_json& summary) const {
  std::vector<ExpectationResult> out;
  for (const Expectation& e : items_) {
    ExpectationResult r;
    r.expectation = e;
    const Measured m = MeasureOne(e, summary);
    r.measured = m.value;
    const std::string expected = std::string("expected ") + (e.at_least ? "at least " : "at most ") +
                                 Number(e.bound);
    if (!m.value) {
      r.passed = false;
      r.detail = "not measured: " + m.why + "; " + expected;
    } else {
      r.passed = e.at_least ? *m.value >= e.bound : *m.value <= e.bound;
      r.detail = "measured " + Number(*m.value) + ", " + expected;
    }
    out.push_back(std::move(r));
  }
  return out;
}

bool AllPassed(const std::vector<ExpectationResult>& results) {
  for (const ExpectationResult& r : results) {
    if (!r.passed) return false;
  }
  return true;
}

nlohmann::ordered_json ExpectationsJson(const std::vector<ExpectationResult>& results) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const ExpectationResult& r : results) {
    const Expectation& e = r.expectation;
    nlohmann::ordered_json j = {{"name", e.name}};
    if (!e.sensor.empty()) j["sensor"] = e.sensor;
    j["bound"] = e.at_least ? "at_least" : "at_most";
    j["value"] = e.bound;
    j["measured"] = r.measured ? nlohmann::ordered_json(*r.measured) : nlohmann::ordered_json();
    j["passed"] = r.passed;
    j["detail"] = r.detail;
    j["where"] = e.where;
    out.push_back(std::move(j));
  }
  return out;
}

std::string XmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string JunitXml(const std::string& suite, const std::vector<ExpectationResult>& results,
                     double time_s) {
  size_t failures = 0;
  for (const ExpectationResult& r : results) failures += !r.passed;
  const std::string n = std::to_string(results.size()), f = std::to_string(failures);
  const std::string t = Number(time_s);
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"mjrescue\" tests=\"" + n + "\" failures=\"" + f + "\" errors=\"0\" time=\"" +
       t + "\">\n";
  x += "  <testsuite name=\"" + XmlEscape(suite) + "\" tests=\"" + n + "\" failures=\"" + f +
       "\" errors=\"0\" skipped=\"0\" time=\"" + t + "\">\n";
  for (const ExpectationResult& r : results) {
    x += "    <testcase classname=\"" + XmlEscape(suite) + "\" name=\"" +
         XmlEscape(r.expectation.Label()) + "\" time=\"0\"";
    if (r.passed) {
      x += "/>\n";
    } else {
      x += ">\n      <failure type=\"expectation\" message=\"" + XmlEscape(r.detail) + "\">" +
           XmlEscape(r.expectation.where + ": " + r.expectation.Label() + ": " + r.detail) +
           "</failure>\n    </testcase>\n";
    }
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

}  // namespace mjr::run
