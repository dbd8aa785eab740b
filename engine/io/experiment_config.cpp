#include "engine/io/experiment_config.h"

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/evo/test_problems.h"
#include "engine/io/strict_yaml.h"
#include "engine/io/surface_file.h"
#include "engine/model/supply_voltage.h"

namespace dyret {

using io_detail::MapReader;

namespace {

double numberIn(MapReader& map, const std::string& key, double fallback, double min, double max) {
  const double value = map.optionalNumber(key).value_or(fallback);
  if (value < min || value > max) {
    map.fail(key, formatNumber(value) + " is outside [" + formatNumber(min) + ", " +
                      formatNumber(max) + "]");
  }
  return value;
}

int integerIn(MapReader& map, const std::string& key, int fallback, int min, int max) {
  if (!map.has(key)) {
    map.optional(key);
    return fallback;
  }
  const std::int64_t value = map.integer(key);
  if (value < min || value > max) {
    map.fail(key, std::to_string(value) + " is outside [" + std::to_string(min) + ", " +
                      std::to_string(max) + "]");
  }
  return static_cast<int>(value);
}

std::string choice(MapReader& map, const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed) {
  const std::string value = map.optionalString(key).value_or(fallback);
  for (const auto& a : allowed) {
    if (a == value) {
      return value;
    }
  }
  std::string list;
  for (const auto& a : allowed) {
    list += (list.empty() ? "" : ", ") + a;
  }
  map.fail(key, "'" + excerpt(value) + "' is not one of " + list);
}

bool flag(MapReader& map, const std::string& key, bool fallback) {
  return map.optionalBool(key).value_or(fallback);
}

void readVariation(MapReader& map, VariationConfig& v, bool test_problem) {
  map.allowOnly({"crossover", "crossover_probability", "sbx_eta", "mutation", "sigma",
                 "sigma_decay", "sigma_min", "polynomial_eta", "mutation_probability"});
  v.crossover = choice(map, "crossover", test_problem ? "sbx" : "none", {"none", "sbx"}) == "sbx"
                    ? VariationConfig::Crossover::kSbx
                    : VariationConfig::Crossover::kNone;
  v.crossover_probability = numberIn(map, "crossover_probability", 0.9, 0.0, 1.0);
  v.sbx_eta = numberIn(map, "sbx_eta", 15.0, 0.0, 1000.0);
  v.mutation = choice(map, "mutation", test_problem ? "polynomial" : "gaussian",
                      {"gaussian", "polynomial"}) == "gaussian"
                   ? VariationConfig::Mutation::kGaussian
                   : VariationConfig::Mutation::kPolynomial;
  v.sigma = numberIn(map, "sigma", 1.0 / 6.0, 0.0, 1.0);
  v.sigma_decay = numberIn(map, "sigma_decay", 0.0, 0.0, 1.0);
  v.sigma_min = numberIn(map, "sigma_min", 0.05, 0.0, 1.0);
  v.polynomial_eta = numberIn(map, "polynomial_eta", 20.0, 0.0, 1000.0);
  v.mutation_probability = numberIn(map, "mutation_probability", -1.0, -1.0, 1.0);
  map.finish();
}

void readPolicy(MapReader& map, FailurePolicy& policy) {
  map.allowOnly({"retries", "then", "falls"});
  policy.retries = integerIn(map, "retries", 1, 0, 100);
  const std::string then = choice(map, "then", "worst", {"worst", "discard", "ask"});
  policy.then = then == "worst"     ? FailurePolicy::Then::kScoreAsWorst
                : then == "discard" ? FailurePolicy::Then::kDiscardAndRedraw
                                    : FailurePolicy::Then::kStopAndAsk;
  policy.falls_are_failures = choice(map, "falls", "score", {"score", "failure"}) == "failure";
  map.finish();
}

}  // namespace

ExperimentConfig parseExperimentConfig(const std::string& text, const std::string& source) {
  const YAML::Node document = io_detail::loadDocument(text, source);
  MapReader root(document, "", source);
  root.allowOnly({"format",
                  "problem",
                  "genes",
                  "controller",
                  "complexity",
                  "morphology_genes",
                  "fixed_morphology",
                  "ground_height_mm",
                  "objectives",
                  "protocol",
                  "surface",
                  "voltage",
                  "population",
                  "population_by_complexity",
                  "generations",
                  "evaluations",
                  "seed",
                  "threads",
                  "variation",
                  "policy",
                  "reference",
                  "order_by_morphology",
                  "keep_samples"});
  const std::string format = root.string("format");
  if (format != kExperimentFormatVersion) {
    root.fail("format", "unknown format version '" + excerpt(format) + "' (this program reads " +
                            kExperimentFormatVersion + ")");
  }
  ExperimentConfig c;
  c.problem = choice(root, "problem", "dyret", {"dyret", "zdt1", "zdt2", "zdt3", "dtlz2"});
  c.genes = integerIn(root, "genes", 0, 0, 1000);
  if (c.isTestProblem() && c.genes != 0 && c.genes < (c.problem == "dtlz2" ? 3 : 2)) {
    root.fail("genes", "too few variables for " + c.problem);
  }
  if (!c.isTestProblem() && root.has("genes")) {
    root.fail("genes", "only for the test problems (a dyret run's genes follow from its "
                       "controller and morphology_genes)");
  }

  // The robot's genome.
  const std::string controller =
      choice(root, "controller", "high_level", {"high_level", "variable_complexity"});
  c.genome.controller = controller == "high_level" ? DyretGenome::Controller::kHighLevel
                                                   : DyretGenome::Controller::kVariableComplexity;
  c.genome.complexity = numberIn(root, "complexity", 0.5, 0.0, 1.0);
  const std::string genes = choice(root, "morphology_genes", "all", {"all", "front_rear", "fixed"});
  c.genome.morphology_genes = genes == "all"          ? DyretGenome::MorphologyGenes::kUniform
                              : genes == "front_rear" ? DyretGenome::MorphologyGenes::kFrontRear
                                                      : DyretGenome::MorphologyGenes::kNone;
  if (const YAML::Node node = root.optional("fixed_morphology"); node.IsDefined()) {
    MapReader m(node, "fixed_morphology", source);
    m.allowOnly({"femur_extension_mm", "tibia_extension_mm"});
    const double femur = numberIn(m, "femur_extension_mm", 0.0, 0.0, 50.0);
    const double tibia = numberIn(m, "tibia_extension_mm", 0.0, 0.0, 95.0);
    m.finish();
    c.genome.fixed_morphology = Morphology::uniform(femur, tibia, MorphologyLimits{});
  }
  if (const YAML::Node node = root.optional("ground_height_mm"); node.IsDefined()) {
    const std::string rule = io_detail::readString(node, "ground_height_mm", source);
    if (rule == "dyret2019") {
      c.genome.ground = GroundHeightRule::dyret2019();
    } else if (rule != "thesis") {
      root.fail("ground_height_mm", "expected thesis or dyret2019");
    }
  }

  // Objectives: a list of names (speed, stability, cost_of_transport) or {name, goal}.
  if (const YAML::Node node = root.optional("objectives"); node.IsDefined()) {
    if (c.isTestProblem()) {
      root.fail("objectives", "test problems have fixed objectives");
    }
    if (!node.IsSequence() || node.size() == 0 || node.size() > 3) {
      root.fail("objectives",
                "expected a list of one to three of speed, stability, cost_of_transport");
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string path = "objectives[" + std::to_string(i) + "]";
      std::string name;
      std::optional<bool> maximise;
      if (node[i].IsMap()) {
        MapReader item(node[i], path, source);
        item.allowOnly({"name", "goal"});
        name = item.string("name");
        if (const auto goal = item.optionalString("goal")) {
          if (*goal != "max" && *goal != "min") {
            item.fail("goal", "expected max or min");
          }
          maximise = *goal == "max";
        }
        item.finish();
      } else {
        name = io_detail::readString(node[i], path, source);
      }
      auto spec = dyretObjective(name);
      if (!spec) {
        io_detail::failAt(source, node[i], path,
                          "unknown objective '" + excerpt(name) + "' (speed, stability, cost_of_transport)");
      }
      if (maximise) {
        spec->maximise = *maximise;
      }
      for (const auto& existing : c.objectives) {
        if (existing.name == spec->name) {
          io_detail::failAt(source, node[i], path, "objective '" + excerpt(name) + "' given twice");
        }
      }
      c.objectives.push_back(*spec);
    }
  }

  c.protocol = choice(root, "protocol", "p3", {"p1", "p3", "p4", "final"});
  try {
    c.surface = resolveSurface(root.optionalString("surface").value_or("lab-carpet"), "surface");
  } catch (const ConfigError& e) {
    root.fail("surface", std::string(e.what()).substr(std::string("surface: ").size()));
  }
  c.voltage_v = numberIn(root, "voltage", kNominalSupplyV, kMinSupplyV, kMaxSupplyV);
  c.population = integerIn(root, "population", c.isTestProblem() ? 100 : 8, 2, 10000);
  c.population_by_complexity = flag(root, "population_by_complexity", false);
  c.generations = integerIn(root, "generations", 8, 1, 100000);
  if (root.has("evaluations") && root.has("generations")) {
    root.fail("evaluations", "give either generations or evaluations, not both");
  }
  if (root.has("evaluations")) {
    // An evaluation budget instead of a number of generations.
    const int budget = integerIn(root, "evaluations", 64, 1, 100000000);
    const int population = c.resolvedPopulation();
    c.generations = std::max(1, (budget + population - 1) / population);
  } else {
    root.optional("evaluations");
  }
  c.seed = static_cast<std::uint64_t>(integerIn(root, "seed", 1, 0, 2147483647));
  c.threads = integerIn(root, "threads", 1, 1, 256);
  {
    const YAML::Node node = root.optional("variation");
    if (node.IsDefined()) {
      MapReader variation(node, "variation", source);
      readVariation(variation, c.variation, c.isTestProblem());
    } else {
      YAML::Node empty(YAML::NodeType::Map);
      MapReader variation(empty, "variation", source);
      readVariation(variation, c.variation, c.isTestProblem());
    }
  }
  if (const YAML::Node node = root.optional("policy"); node.IsDefined()) {
    MapReader policy(node, "policy", source);
    readPolicy(policy, c.policy);
  }
  if (const YAML::Node node = root.optional("reference"); node.IsDefined()) {
    c.reference = io_detail::readNumberList(node, "reference", source);
    if (c.reference.size() != c.resolvedObjectives().size()) {
      root.fail("reference", "expected " + std::to_string(c.resolvedObjectives().size()) +
                                 " numbers, one per objective");
    }
  }
  if (root.has("order_by_morphology")) {
    c.order_by_morphology = root.optionalBool("order_by_morphology");
  } else {
    root.optional("order_by_morphology");
  }
  c.keep_samples = flag(root, "keep_samples", false);
  root.finish();
  return c;
}

ExperimentConfig loadExperimentConfig(const std::filesystem::path& path) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  return parseExperimentConfig(*text, path.string());
}

}  // namespace dyret
