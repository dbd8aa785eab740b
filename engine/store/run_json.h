#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/evo/nsga2.h"

namespace dyret {

/// The whole NSGA-II state as JSON (exact numbers, the random engine's text), and back.
/// @throws StoreError when the text is not such a state.
std::string nsga2StateToJson(const Nsga2State& state);
Nsga2State nsga2StateFromJson(const std::string& json);

/// Small JSON helpers for the run store's columns.
std::string numbersToJson(const std::vector<double>& values);
std::vector<double> numbersFromJson(const std::string& json);
std::string idsToJson(const std::vector<std::int64_t>& ids);
std::vector<std::int64_t> idsFromJson(const std::string& json);
std::string measurementsToJson(const std::map<std::string, double>& values);
std::map<std::string, double> measurementsFromJson(const std::string& json);

}  // namespace dyret
