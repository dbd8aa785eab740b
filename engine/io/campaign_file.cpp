#include "engine/io/campaign_file.h"

#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/text_file.h"
#include "engine/eval/protocol.h"
#include "engine/io/experiment_config.h"
#include "engine/io/strict_yaml.h"
#include "engine/io/surface_file.h"

namespace dyret {

namespace {

using io_detail::MapReader;

/// A value node as one line of YAML: a scalar as written, anything else in flow style.
std::string yamlText(const YAML::Node& node) {
  if (node.IsScalar()) {
    return node.Scalar();
  }
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

bool isNameCharacter(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
}

/// A value as a piece of a file name: letters, digits, '.', '-' and '+'; a list's brackets,
/// quotes and spaces are left out and its commas become '+' ("[speed, stability]" is
/// "speed+stability"); other characters become '_'.
std::string namePiece(const std::string& value) {
  std::string out;
  for (char c : value) {
    if (c == '[' || c == ']' || c == '{' || c == '}' || c == ' ' || c == '"' || c == '\'') {
      continue;
    }
    out += c == ',' ? '+' : isNameCharacter(c) ? c : '_';
  }
  return out.empty() ? "_" : out;
}

/// `{from: 0, to: 1, step: 0.1}`: from, from + step, ... up to `to` (inclusive, to 1e-9).
std::vector<std::string> rangeValues(const YAML::Node& node, const std::string& path,
                                     const std::string& source) {
  MapReader range(node, path, source);
  range.allowOnly({"from", "to", "step"});
  const double from = range.number("from");
  const double to = range.number("to");
  const double step = range.number("step");
  range.finish();
  if (!(step > 0.0)) {
    range.fail("step", "must be > 0");
  }
  if (to < from) {
    range.fail("to", "must be >= from (" + formatNumber(from) + ")");
  }
  const double count = std::floor((to - from) / step + 1e-9) + 1.0;
  if (count > 1000) {
    range.fail("step", "gives more than 1000 values");
  }
  std::vector<std::string> values;
  for (int i = 0; i < static_cast<int>(count); ++i) {
    // Rounded to 1e-9 so that 0.1 * 3 is written 0.3.
    const double value = std::round((from + i * step) * 1e9) / 1e9;
    values.push_back(formatNumber(value));
  }
  return values;
}

/// `{name: speed, objectives: [speed], population: 8}`: the value's name, and the keys it sets.
std::string readNamedValue(const YAML::Node& node, const std::string& path,
                           const std::string& source, std::vector<ConfigOverride>& settings) {
  const YAML::Node name = node["name"];
  if (!name || !name.IsScalar() || name.Scalar().empty()) {
    io_detail::failAt(source, node, path, "a value that sets several keys needs a name: ");
  }
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (key == "name") {
      continue;
    }
    if (key == "format") {
      io_detail::failAt(source, entry.first, path + ".format", "the format cannot be set");
    }
    settings.push_back(
        {key, entry.second.IsNull() ? std::nullopt : std::optional(yamlText(entry.second))});
  }
  if (settings.empty()) {
    io_detail::failAt(source, node, path, "the value " + name.Scalar() + " sets no key");
  }
  return name.Scalar();
}

CampaignAxis readAxis(const std::string& key, const YAML::Node& node, const std::string& path,
                      const std::string& source) {
  CampaignAxis axis{key, {}, {}};
  if (node.IsMap()) {
    axis.values = rangeValues(node, path, source);
    for (const auto& value : axis.values) {
      axis.settings.push_back({{key, value}});
    }
  } else if (node.IsSequence()) {
    for (const auto& value : node) {
      if (value.IsNull()) {
        io_detail::failAt(source, value, path, "a value of the grid cannot be empty");
      }
      if (value.IsMap()) {
        axis.values.push_back(readNamedValue(value, path, source, axis.settings.emplace_back()));
      } else {
        axis.values.push_back(yamlText(value));
        axis.settings.push_back({{key, axis.values.back()}});
      }
    }
  } else {
    io_detail::failAt(source, node, path,
                      "expected a list of values or {from: ..., to: ..., step: ...}");
  }
  if (axis.values.empty()) {
    io_detail::failAt(source, node, path, "needs at least one value");
  }
  std::set<std::string> seen;
  for (const auto& value : axis.values) {
    if (!seen.insert(value).second) {
      io_detail::failAt(source, node, path, "the value " + excerpt(value) + " is there twice");
    }
  }
  return axis;
}

/// Steps `index` to the next grid point, the last axis fastest. @return false after the last
bool nextGridPoint(const std::vector<CampaignAxis>& grid, std::vector<std::size_t>& index) {
  for (std::size_t a = grid.size(); a-- > 0;) {
    if (++index[a] < grid[a].values.size()) {
      return true;
    }
    index[a] = 0;
  }
  return false;
}

CampaignReevaluation readReevaluation(const YAML::Node& node, const std::string& source) {
  MapReader map(node, "reevaluate", source);
  map.allowOnly({"groups", "individuals", "times", "conditions"});
  CampaignReevaluation out;
  if (const YAML::Node groups = map.optional("groups"); groups.IsDefined()) {
    if (!groups.IsSequence() || groups.size() == 0) {
      io_detail::failAt(source, groups, "reevaluate.groups", "expected a list of group names");
    }
    for (const auto& group : groups) {
      out.groups.push_back(io_detail::readString(group, "reevaluate.groups", source));
    }
  }
  if (map.has("individuals")) {
    out.individuals = static_cast<int>(map.integer("individuals"));
    if (out.individuals < 1 || out.individuals > 100) {
      map.fail("individuals", "1..100 per group");
    }
  }
  if (map.has("times")) {
    out.times = static_cast<int>(map.integer("times"));
    if (out.times < 1 || out.times > 1000) {
      map.fail("times", "1..1000 walks");
    }
  }
  const YAML::Node conditions = map.require("conditions");
  if (!conditions.IsSequence() || conditions.size() == 0 || conditions.size() > 20) {
    io_detail::failAt(source, conditions, "reevaluate.conditions",
                      "expected a list of 1..20 conditions {name, voltage, surface, protocol}");
  }
  std::set<std::string> names;
  for (const auto& entry : conditions) {
    MapReader c(entry, "reevaluate.conditions", source);
    c.allowOnly({"name", "voltage", "surface", "protocol"});
    ReevaluationCondition condition;
    condition.name = c.string("name");
    if (!isFileName(condition.name) || !names.insert(condition.name).second) {
      c.fail("name", "a name of its own: letters, digits, '.', '-', '+' or '_'");
    }
    condition.voltage_v = c.optionalNumber("voltage");
    if (condition.voltage_v && !(*condition.voltage_v >= 10.0 && *condition.voltage_v <= 16.0)) {
      c.fail("voltage", "10..16 V");
    }
    condition.surface = c.optionalString("surface").value_or("");
    if (!condition.surface.empty()) {
      resolveSurface(condition.surface, source + ": reevaluate.conditions.surface");
    }
    condition.protocol = c.optionalString("protocol").value_or("");
    if (!condition.protocol.empty() && !findProtocol(condition.protocol)) {
      c.fail("protocol", "p1, p3, p4 or final");
    }
    c.finish();
    out.conditions.push_back(std::move(condition));
  }
  map.finish();
  return out;
}

}  // namespace

CampaignSpec parseCampaignSpec(const std::string& text, const std::string& source) {
  const YAML::Node root = io_detail::loadDocument(text, source);
  MapReader top(root, "", source);
  top.allowOnly(
      {"format", "name", "base", "set", "grid", "replicate", "budgets", "compare", "reevaluate"});
  const std::string format = top.string("format");
  if (format != kCampaignFormatVersion) {
    top.fail("format",
             "expected " + std::string(kCampaignFormatVersion) + ", got " + excerpt(format));
  }
  CampaignSpec spec;
  spec.name = top.optionalString("name").value_or(std::filesystem::path(source).stem().string());
  if (!isFileName(spec.name)) {
    top.fail("name", "use 1..100 letters, digits, '.', '-', '+' or '_'");
  }
  spec.base = top.string("base");
  if (spec.base.empty()) {
    top.fail("base", "names the base experiment file");
  }

  if (const YAML::Node set = top.optional("set"); set.IsDefined()) {
    if (!set.IsMap()) {
      io_detail::failAt(source, set, "set", "expected a mapping of experiment keys to values");
    }
    for (const auto& entry : set) {
      const std::string key = entry.first.as<std::string>();
      if (key == "format") {
        io_detail::failAt(source, entry.first, "set.format", "the format cannot be set");
      }
      // An empty value (`generations: ~`) takes the key out of the base experiment.
      spec.set.push_back(
          {key, entry.second.IsNull() ? std::nullopt : std::optional(yamlText(entry.second))});
    }
  }

  const YAML::Node grid = top.require("grid");
  if (!grid.IsMap() || grid.size() == 0) {
    io_detail::failAt(source, grid, "grid", "expected a mapping of experiment keys to values");
  }
  for (const auto& entry : grid) {
    const std::string key = entry.first.as<std::string>();
    const std::string path = "grid." + key;
    if (key == "format") {
      io_detail::failAt(source, entry.first, path, "the format is no axis");
    }
    for (const auto& fixed : spec.set) {
      if (fixed.key == key) {
        io_detail::failAt(source, entry.first, path, "is under set: too");
      }
    }
    spec.grid.push_back(readAxis(key, entry.second, path, source));
  }
  long long runs = 1;
  for (const auto& axis : spec.grid) {
    runs *= static_cast<long long>(axis.values.size());
    if (runs > 100000) {
      top.fail("grid", "expands into more than 100000 runs");
    }
  }

  if (const auto replicate = top.optionalString("replicate")) {
    spec.replicate = *replicate;
    bool found = false;
    for (const auto& axis : spec.grid) {
      found = found || axis.key == spec.replicate;
    }
    if (!found) {
      top.fail("replicate", "names no axis of the grid: " + excerpt(spec.replicate));
    }
  }

  if (const YAML::Node budgets = top.optional("budgets"); budgets.IsDefined()) {
    if (!budgets.IsSequence() || budgets.size() == 0) {
      io_detail::failAt(source, budgets, "budgets", "expected a list of evaluation counts");
    }
    for (const auto& budget : budgets) {
      const std::int64_t value = io_detail::readInteger(budget, "budgets", source);
      if (value < 1 || value > 100000000) {
        io_detail::failAt(source, budget, "budgets", "a budget is 1..100000000 evaluations");
      }
      if (!spec.budgets.empty() && value <= spec.budgets.back()) {
        io_detail::failAt(source, budget, "budgets", "budgets go up");
      }
      spec.budgets.push_back(value);
    }
  }

  if (const YAML::Node compare = top.optional("compare"); compare.IsDefined()) {
    if (!compare.IsSequence()) {
      io_detail::failAt(source, compare, "compare", "expected a list of [group, group] pairs");
    }
    for (const auto& pair : compare) {
      if (!pair.IsSequence() || pair.size() != 2 || !pair[0].IsScalar() || !pair[1].IsScalar()) {
        io_detail::failAt(source, pair, "compare", "expected a pair [group, group]");
      }
      if (pair[0].Scalar() == pair[1].Scalar()) {
        io_detail::failAt(source, pair, "compare", "a group is compared with another one");
      }
      spec.compare.emplace_back(pair[0].Scalar(), pair[1].Scalar());
    }
  }
  if (const YAML::Node reevaluate = top.optional("reevaluate"); reevaluate.IsDefined()) {
    spec.reevaluation = readReevaluation(reevaluate, source);
  }
  top.finish();
  return spec;
}

CampaignPlan expandCampaign(const CampaignSpec& spec, const std::string& base_text,
                            const std::string& source) {
  // The base must be a valid experiment first, so its errors name its own lines.
  parseExperimentConfig(base_text, source + ": base");
  CampaignPlan plan{spec, {}, {}};
  std::vector<std::size_t> index(spec.grid.size(), 0);
  std::set<std::string> names;
  std::set<std::string> groups;
  std::vector<std::vector<ConfigOverride>> overrides;
  // Every run named first, so that a clash is reported before any value.
  do {
    PlannedRun run;
    std::vector<ConfigOverride>& changes = overrides.emplace_back(spec.set);
    std::string group;
    for (std::size_t a = 0; a < spec.grid.size(); ++a) {
      const CampaignAxis& axis = spec.grid[a];
      const std::string& value = axis.values[index[a]];
      run.point.emplace_back(axis.key, value);
      run.name += (run.name.empty() ? "" : "_") + namePiece(axis.key) + "-" + namePiece(value);
      if (axis.key != spec.replicate) {
        group += (group.empty() ? "" : ", ") + axis.key + "=" + value;
      }
      changes.insert(changes.end(), axis.settings[index[a]].begin(), axis.settings[index[a]].end());
    }
    run.group = group.empty() ? "all" : group;
    if (!names.insert(run.name).second) {
      throw ConfigError(source + ": grid: two runs would both be named " + run.name +
                        "; use values that differ in letters or digits");
    }
    if (run.name.size() > 200) {
      throw ConfigError(source + ": grid: the run name " + excerpt(run.name) +
                        " is longer than 200 characters");
    }
    if (groups.insert(run.group).second) {
      plan.groups.push_back(run.group);
    }
    plan.runs.push_back(std::move(run));
  } while (nextGridPoint(spec.grid, index));

  for (const auto& [x, y] : spec.compare) {
    for (const auto& name : {x, y}) {
      if (!groups.count(name)) {
        throw ConfigError(source + ": compare: no group is named " + excerpt(name) +
                          " (the groups are " + plan.groups.front() +
                          (plan.groups.size() > 1 ? ", ..." : "") + ")");
      }
    }
  }
  if (spec.reevaluation) {
    for (const auto& name : spec.reevaluation->groups) {
      if (!groups.count(name)) {
        throw ConfigError(source + ": reevaluate.groups: no group is named " + excerpt(name));
      }
    }
  }
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    PlannedRun& run = plan.runs[i];
    run.config_text =
        applyExperimentOverrides(base_text, source + ": run " + run.name, overrides[i]);
    const ExperimentConfig config =
        parseExperimentConfig(run.config_text, source + ": run " + run.name);
    run.evaluations_planned =
        static_cast<std::int64_t>(config.generations) * config.resolvedPopulation();
  }
  return plan;
}

CampaignPlan loadCampaign(const std::filesystem::path& path) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  const CampaignSpec spec = parseCampaignSpec(*text, path.string());
  const std::filesystem::path base = path.parent_path() / spec.base;
  const auto base_text = readWholeFile(base);
  if (!base_text) {
    throw ConfigError(path.string() + ": base: " + base.string() +
                      ": no such file or not readable");
  }
  return expandCampaign(spec, *base_text, path.string());
}

}  // namespace dyret
