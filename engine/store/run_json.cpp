#include "engine/store/run_json.h"

#include <nlohmann/json.hpp>

#include "engine/core/error.h"

namespace dyret {

using Json = nlohmann::json;

namespace {

Json individualJson(const Individual& ind) {
  return Json{
      {"id", ind.id},           {"generation", ind.generation}, {"genes", ind.genes},
      {"parents", ind.parents}, {"objectives", ind.objectives}, {"evaluated", ind.evaluated},
      {"rank", ind.rank},       {"crowding", ind.crowding}};
}

Individual individualFrom(const Json& j) {
  Individual ind;
  ind.id = j.at("id").get<std::int64_t>();
  ind.generation = j.at("generation").get<int>();
  ind.genes = j.at("genes").get<std::vector<double>>();
  ind.parents = j.at("parents").get<std::vector<std::int64_t>>();
  ind.objectives = j.at("objectives").get<std::vector<double>>();
  ind.evaluated = j.at("evaluated").get<bool>();
  ind.rank = j.at("rank").get<int>();
  // Infinite crowding distances are written as null.
  ind.crowding = j.at("crowding").is_null() ? std::numeric_limits<double>::infinity()
                                            : j.at("crowding").get<double>();
  return ind;
}

}  // namespace

std::string nsga2StateToJson(const Nsga2State& s) {
  const VariationConfig& v = s.config.variation;
  Json json;
  json["config"] = {
      {"population", s.config.population},
      {"crossover", v.crossover == VariationConfig::Crossover::kSbx ? "sbx" : "none"},
      {"crossover_probability", v.crossover_probability},
      {"sbx_eta", v.sbx_eta},
      {"mutation", v.mutation == VariationConfig::Mutation::kGaussian ? "gaussian" : "polynomial"},
      {"sigma", v.sigma},
      {"sigma_decay", v.sigma_decay},
      {"sigma_min", v.sigma_min},
      {"polynomial_eta", v.polynomial_eta},
      {"mutation_probability", v.mutation_probability}};
  json["gene_count"] = s.gene_count;
  Json objectives = Json::array();
  for (const auto& o : s.objectives) {
    objectives.push_back({{"name", o.name}, {"maximise", o.maximise}});
  }
  json["objectives"] = objectives;
  json["generation"] = s.generation;
  json["next_id"] = s.next_id;
  json["random_state"] = s.random_state;
  json["population"] = Json::array();
  for (const auto& ind : s.population) {
    json["population"].push_back(individualJson(ind));
  }
  json["pending"] = Json::array();
  for (const auto& ind : s.pending) {
    json["pending"].push_back(individualJson(ind));
  }
  return json.dump();
}

Nsga2State nsga2StateFromJson(const std::string& text) {
  try {
    const Json json = Json::parse(text);
    Nsga2State s;
    const Json& c = json.at("config");
    s.config.population = c.at("population").get<int>();
    VariationConfig& v = s.config.variation;
    v.crossover = c.at("crossover").get<std::string>() == "sbx" ? VariationConfig::Crossover::kSbx
                                                                : VariationConfig::Crossover::kNone;
    v.crossover_probability = c.at("crossover_probability").get<double>();
    v.sbx_eta = c.at("sbx_eta").get<double>();
    v.mutation = c.at("mutation").get<std::string>() == "gaussian"
                     ? VariationConfig::Mutation::kGaussian
                     : VariationConfig::Mutation::kPolynomial;
    v.sigma = c.at("sigma").get<double>();
    v.sigma_decay = c.at("sigma_decay").get<double>();
    v.sigma_min = c.at("sigma_min").get<double>();
    v.polynomial_eta = c.at("polynomial_eta").get<double>();
    v.mutation_probability = c.at("mutation_probability").get<double>();
    s.gene_count = json.at("gene_count").get<int>();
    for (const Json& o : json.at("objectives")) {
      s.objectives.push_back({o.at("name").get<std::string>(), o.at("maximise").get<bool>()});
    }
    s.generation = json.at("generation").get<int>();
    s.next_id = json.at("next_id").get<std::int64_t>();
    s.random_state = json.at("random_state").get<std::string>();
    for (const Json& ind : json.at("population")) {
      s.population.push_back(individualFrom(ind));
    }
    for (const Json& ind : json.at("pending")) {
      s.pending.push_back(individualFrom(ind));
    }
    return s;
  } catch (const Json::exception& e) {
    throw StoreError(std::string("the saved algorithm state is damaged: ") + e.what());
  }
}

std::string numbersToJson(const std::vector<double>& values) {
  return Json(values).dump();
}
std::vector<double> numbersFromJson(const std::string& json) {
  return Json::parse(json).get<std::vector<double>>();
}
std::string idsToJson(const std::vector<std::int64_t>& ids) {
  return Json(ids).dump();
}
std::vector<std::int64_t> idsFromJson(const std::string& json) {
  return Json::parse(json).get<std::vector<std::int64_t>>();
}
std::string measurementsToJson(const std::map<std::string, double>& values) {
  return Json(values).dump();
}
std::map<std::string, double> measurementsFromJson(const std::string& json) {
  return Json::parse(json).get<std::map<std::string, double>>();
}

}  // namespace dyret
