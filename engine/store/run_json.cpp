#include "engine/store/run_json.h"

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/evo/experiment_fields.h"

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
  Json config = {{"population", s.config.population}};
  for (const auto& field : variationFields()) {
    if (field.choice) {
      config[field.key] = field.choice(s.config.variation);
    } else {
      config[field.key] = field.number(s.config.variation);
    }
  }
  Json json;
  json["config"] = config;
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
    for (const auto& field : variationFields()) {
      if (field.choice) {
        const std::string saved = c.at(field.key).get<std::string>();
        if (!isChoice(field, saved)) {
          throw StoreError("the saved algorithm state is damaged: config." + field.key + ": '" +
                           saved.substr(0, 40) + "'");
        }
        field.setChoice(s.config.variation, saved);
      } else {
        field.setNumber(s.config.variation, c.at(field.key).get<double>());
      }
    }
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
