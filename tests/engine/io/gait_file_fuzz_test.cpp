// Mutated and random input to the gait file reader: it either reads a valid gait or throws
// ConfigError; nothing else (no crash, no other exception, no non-finite value).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/core/error.h"
#include "engine/gait/gait_fields.h"
#include "engine/io/gait_file.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

void expectValidOrConfigError(const std::string& text) {
  try {
    const GaitFile file = parseGaitFile(text, "fuzz.yaml");
    const auto& fields = gaitFields(file.gait);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const double value = gaitFieldValue(file.gait, i);
      ASSERT_TRUE(std::isfinite(value));
      ASSERT_GE(value, fields[i].min);
      ASSERT_LE(value, fields[i].max);
    }
  } catch (const ConfigError& e) {
    ASSERT_NE(std::string(e.what()).rfind("fuzz.yaml", 0), std::string::npos);
  } catch (const std::exception& e) {
    FAIL() << "unexpected exception " << e.what() << " for input:\n" << text;
  }
}

TEST(GaitFileFuzz, MutatedPresets) {
  std::mt19937_64 rng(2026);
  const std::string alphabet = "{}[]:,-#\"'!&*|>%@` \n\t0123456789.eE+abcxyz_";
  const std::vector<std::string> seeds = {
      formatGaitFile(loadGaitFile(test::gaitPreset("p2-base")), GaitFormat::kYaml),
      formatGaitFile(loadGaitFile(test::gaitPreset("conservative-individual")), GaitFormat::kJson),
      formatGaitFile(loadGaitFile(test::gaitPreset("p4-conservative")), GaitFormat::kDyretRos)};
  for (int iteration = 0; iteration < 6000; ++iteration) {
    std::string text = seeds[iteration % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + rng() % 8);
          break;
        case 2:
          text.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        case 3:
          text.resize(at);  // truncated file
          break;
      }
    }
    expectValidOrConfigError(text);
  }
}

TEST(GaitFileFuzz, RandomBytes) {
  std::mt19937_64 rng(7);
  for (int iteration = 0; iteration < 2000; ++iteration) {
    std::string text(rng() % 200, '\0');
    for (char& c : text) {
      c = static_cast<char>(rng() % 256);
    }
    expectValidOrConfigError(text);
  }
  expectValidOrConfigError(std::string(100000, '['));  // deep nesting
  expectValidOrConfigError(std::string(100000, '{'));
}

}  // namespace
}  // namespace dyret
