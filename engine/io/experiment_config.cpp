#include "engine/io/experiment_config.h"

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/evo/experiment_fields.h"
#include "engine/evo/test_problems.h"
#include "engine/io/field_reader.h"
#include "engine/io/robot_revision_file.h"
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

}  // namespace

ExperimentConfig parseExperimentConfig(const std::string& text, const std::string& source,
                                       const std::optional<RobotRevision>& unnamed_robot) {
  const YAML::Node document = io_detail::loadDocument(text, source);
  MapReader root(document, "", source);
  root.allowOnly(io_detail::fieldKeys(
      experimentFields(), {"format", "robot", "fixed_morphology", "ground_height_mm", "objectives",
                           "surface", "evaluations", "variation", "policy", "reference",
                           "order_by_morphology"}));
  const std::string format = root.string("format");
  if (format != kExperimentFormatVersion) {
    root.fail("format", "unknown format version '" + excerpt(format) + "' (this program reads " +
                            kExperimentFormatVersion + ")");
  }
  // The problem first: the defaults of the other fields depend on it.
  ExperimentConfig problem;
  io_detail::readField(root, experimentFields().front(), problem);
  ExperimentConfig c = experimentDefaults(problem.isTestProblem());
  c.problem = problem.problem;
  for (std::size_t i = 1; i < experimentFields().size(); ++i) {
    io_detail::readField(root, experimentFields()[i], c);
  }
  if (!physicsEngineBuilt(c.physics)) {
    root.fail("physics", "this build has no " + physicsEngineName(c.physics) +
                             " (install libmujoco-dev and build again)");
  }
  if (c.isTestProblem() && c.genes != 0 && c.genes < (c.problem == "dtlz2" ? 3 : 2)) {
    root.fail("genes", "too few variables for " + c.problem);
  }
  if (!c.isTestProblem() && root.has("genes")) {
    root.fail("genes", "only for the test problems (a dyret run's genes follow from its "
                       "controller and morphology_genes)");
  }

  // The robot revision: its controller rules and ranges go into the genome.
  if (const auto robot = root.optionalString("robot")) {
    try {
      c.robot = resolveRobotRevision(*robot, "robot");
    } catch (const ConfigError& error) {
      root.fail("robot", error.what());
    }
  } else {
    c.robot = unnamed_robot ? *unnamed_robot : resolveRobotRevision(kDefaultRobotRevision);
  }
  c.genome.ground = c.robot.rules.ground;
  c.genome.rear_leg_offset_mm = c.robot.rules.rear_leg_offset_mm;
  c.genome.fixed_lift_duration = c.robot.rules.fixed_lift_duration;
  c.genome.limits = c.robot.limits;

  // The robot's genome, beyond its scalar fields.
  if (const YAML::Node node = root.optional("fixed_morphology"); node.IsDefined()) {
    MapReader m(node, "fixed_morphology", source);
    m.allowOnly({"femur_extension_mm", "tibia_extension_mm"});
    const ExtensionRange& f = c.robot.limits.femur;
    const ExtensionRange& t = c.robot.limits.tibia;
    const double femur = numberIn(m, "femur_extension_mm", f.min_mm, f.min_mm, f.max_mm);
    const double tibia = numberIn(m, "tibia_extension_mm", t.min_mm, t.min_mm, t.max_mm);
    m.finish();
    c.genome.fixed_morphology = Morphology::uniform(femur, tibia, c.robot.limits);
  }
  if (const YAML::Node node = root.optional("ground_height_mm"); node.IsDefined()) {
    const std::string rule = io_detail::readString(node, "ground_height_mm", source);
    if (rule == "dyret2019") {
      c.genome.ground = GroundHeightRule::dyret2019();
    } else if (rule == "thesis") {
      c.genome.ground = GroundHeightRule::thesis();
    } else {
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
                "expected a list of one to three of speed, stability, cost_of_transport, "
                "engine_disagreement");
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
                          "unknown objective '" + excerpt(name) +
                              "' (speed, stability, cost_of_transport, engine_disagreement)");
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

  try {
    c.surface = resolveSurface(root.optionalString("surface").value_or("lab-carpet"), "surface");
  } catch (const ConfigError& e) {
    root.fail("surface", std::string(e.what()).substr(std::string("surface: ").size()));
  }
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
  if (const YAML::Node node = root.optional("variation"); node.IsDefined()) {
    MapReader variation(node, "variation", source);
    variation.allowOnly(io_detail::fieldKeys(variationFields()));
    io_detail::readFields(variation, variationFields(), c.variation);
    variation.finish();
  }
  if (const YAML::Node node = root.optional("policy"); node.IsDefined()) {
    MapReader policy(node, "policy", source);
    policy.allowOnly(io_detail::fieldKeys(policyFields()));
    io_detail::readFields(policy, policyFields(), c.policy);
    policy.finish();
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
  if (const std::string missing = c.robot.missingTerrainSensors();
      c.sense_terrain && !missing.empty()) {
    root.fail("sense_terrain", missing);
  }
  if (c.walksInBothEngines() && !physicsEngineBuilt(PhysicsEngine::kMujoco)) {
    root.fail(root.has("max_engine_disagreement") ? "max_engine_disagreement" : "objectives",
              "walks in both physics engines, and this build has no mujoco (install "
              "libmujoco-dev and build again)");
  }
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
