#pragma once
// A scenario's `expectations:`: what a run must show for CI to pass, checked against the
// run's summary when it ends. Each entry is a bound on one measured value:
//
//   expectations:
//     victims_found: {vision: 2, victim_sensor: 3}  # at least, per sensor (or one number:
//                                                   #   every victim sensor mounted)
//     hands_found / chairs_found / plants_found:    # the same for the other families
//     median_error_m: {vision: 0.5}                 # at most, victims found (per sensor)
//     false_reports: {vision: 2, victim_sensor: 2}  # at most, all families (per sensor)
//     range_ratio: 0.8       # at least: vision's median first range over the VictimSensor's
//     real_time_factor: 0.5  # at least: simulated seconds per wall second
//     collisions: 0          # at most
//
// Per-sensor keys take `vision` and `victim_sensor`. An expectation of a sensor that the run
// did not mount, or of a value with nothing to measure (a median error with no victim
// found), fails as "not measured". Unknown names, sensors and bad values throw at their
// file:line:column before the run starts.

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/yaml_reader.h"

namespace mjr::run {

/// `mjrescue run`'s exit status when the run finished and some expectation failed.
constexpr int kExitExpectationsFailed = 3;

/// One bound on one measured value.
struct Expectation {
  std::string name;    ///< the key: "victims_found", "real_time_factor", ...
  std::string sensor;  ///< "vision" / "victim_sensor" for per-sensor keys, else ""
  bool at_least = true;  ///< false: at most
  double bound = 0;
  std::string where;   ///< "file:line:column" of the value
  YAML::Mark mark;     ///< its mark, for messages

  /// "victims_found (vision) >= 2".
  std::string Label() const;
};

/// An expectation checked against a run.
struct ExpectationResult {
  Expectation expectation;
  std::optional<double> measured;  ///< none: not measured
  bool passed = false;
  std::string detail;  ///< "measured 1, expected at least 2" / "not measured: ..."
};

class Expectations {
 public:
  Expectations() = default;
  /// Reads the section (null or {} = none). Throws the reader's error at the bad entry.
  static Expectations FromYaml(const YamlReader& reader, const YAML::Node& node);

  /// Resolves the sensors against `sensors`, the sensor types the scenario mounts on some
  /// robot: a per-sensor key given one number becomes one expectation per victim sensor
  /// mounted. Throws the reader's error at an expectation whose sensor is not mounted.
  void ResolveSensors(const YamlReader& reader, const std::set<std::string>& sensors);

  /// Checks each expectation against summary.json's content (objects totals,
  /// real_time_factor, collisions).
  std::vector<ExpectationResult> Check(const nlohmann::ordered_json& summary) const;

  const std::vector<Expectation>& items() const { return items_; }
  bool empty() const { return items_.empty(); }

 private:
  std::vector<Expectation> items_;
};

/// True when every result passed.
bool AllPassed(const std::vector<ExpectationResult>& results);

/// The results for summary.json: [{name, sensor, bound, at_least, measured, passed, detail}].
nlohmann::ordered_json ExpectationsJson(const std::vector<ExpectationResult>& results);

/// JUnit XML: one testsuite named `suite` (the scenario file), one testcase per expectation,
/// a <failure> with the measured value for each that failed; `time_s` the run's wall time.
std::string JunitXml(const std::string& suite, const std::vector<ExpectationResult>& results,
                     double time_s);

/// XML text with &, <, >, " and ' escaped.
std::string XmlEscape(const std::string& text);

}  // namespace mjr::run
