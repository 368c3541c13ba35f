// Fuzz target: a scenario file as `mjrescue run` reads it (scenes/scenario.h, then every
// section: robots, sensors, mapping, corruptions, expectations; run/scenario_run.h's
// ReadRunSetup). Building the world is left out: it is procedural, not parsing.

#include <cstdlib>

#include "common/option_error.h"
#include "common/yaml_reader.h"
#include "run/scenario_run.h"
#include "scenes/scenario.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mjr;
  fuzz::ExpectOnly<scenes::ScenarioError, YamlError, OptionError>("fuzz.yaml", [&] {
    const scenes::Scenario s = scenes::ParseScenario(fuzz::Text(data, size), "fuzz.yaml");
    run::RunRequest request;
    (void)run::ReadRunSetup(s, request);
  });
  return 0;
}
