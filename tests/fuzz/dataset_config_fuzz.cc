// Fuzz target: a `mjrescue generate` config (training/dataset/dataset_config.h), relative
// paths resolved against the shipped configs' folder.

#include "common/option_error.h"
#include "common/yaml_reader.h"
#include "tests/fuzz/fuzz_support.h"
#include "training/dataset/dataset_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mjr;
  fuzz::ExpectOnly<training::ConfigError, YamlError, OptionError>("fuzz.yaml", [&] {
    (void)training::ParseDatasetConfig(fuzz::Text(data, size), "fuzz.yaml",
                                       std::string(MJRESCUE_SOURCE_DIR) + "/training/configs");
  });
  return 0;
}
