#include "engine/io/operator_script.h"

#include <iostream>

#include "engine/core/error.h"
#include "engine/core/text_file.h"
#include "engine/io/strict_yaml.h"

namespace dyret::hw {

namespace {

/// A key that is one word or a list of words, each from `allowed`.
std::vector<std::string> words(io_detail::MapReader& map, const std::string& key,
                               const std::vector<std::string>& allowed,
                               const std::vector<std::string>& fallback) {
  const YAML::Node node = map.optional(key);
  if (!node.IsDefined() || node.IsNull()) {
    return fallback;
  }
  std::vector<std::string> out;
  const auto check = [&](const YAML::Node& item) {
    if (!item.IsScalar()) {
      map.fail(key, "expected a word or a list of words");
    }
    const std::string w = item.as<std::string>();
    bool ok = false;
    std::string options;
    for (const auto& a : allowed) {
      ok = ok || a == w;
      options += (options.empty() ? "" : ", ") + a;
    }
    if (!ok) {
      map.fail(key, "'" + excerpt(w) + "' is not one of " + options);
    }
    out.push_back(w);
  };
  if (node.IsSequence()) {
    for (const auto& item : node)
      check(item);
  } else {
    check(node);
  }
  if (out.empty()) {
    map.fail(key, "needs at least one answer");
  }
  return out;
}

}  // namespace

ScriptedOperator ScriptedOperator::parse(const std::string& text, const std::string& source) {
  const YAML::Node document = io_detail::loadDocument(text, source);
  io_detail::MapReader root(document, "", source);
  root.allowOnly({"format", "ready", "after_fall", "after_problem", "distance_m"});
  if (root.string("format") != "dyret-operator/1") {
    root.fail("format", "expected dyret-operator/1");
  }
  ScriptedOperator op;
  op.ready_ = words(root, "ready", {"auto", "stop"}, {"auto"});
  op.after_fall_.clear();
  for (const auto& w :
       words(root, "after_fall", {"retry", "fallen", "discard"}, {"retry", "fallen"})) {
    op.after_fall_.push_back(w == "retry"    ? FallChoice::kRetry
                             : w == "fallen" ? FallChoice::kScoreAsFallen
                                             : FallChoice::kDiscard);
  }
  op.after_problem_.clear();
  for (const auto& w : words(root, "after_problem", {"resume", "stop"}, {"resume"})) {
    op.after_problem_.push_back(w == "resume" ? ProblemChoice::kResume : ProblemChoice::kStop);
  }
  const YAML::Node distances = root.optional("distance_m");
  if (distances.IsDefined() && !distances.IsNull()) {
    const auto add = [&](const YAML::Node& item) {
      double d = 0.0;
      try {
        d = item.as<double>();
      } catch (const YAML::Exception&) {
        root.fail("distance_m", "expected distances in metres");
      }
      if (!(d >= 0.0 && d < 100.0)) {
        root.fail("distance_m", "a distance must be in 0..100 m");
      }
      op.distance_m_.push_back(d);
    };
    if (distances.IsSequence()) {
      for (const auto& item : distances)
        add(item);
    } else {
      add(distances);
    }
  }
  root.finish();
  return op;
}

ScriptedOperator ScriptedOperator::load(const std::filesystem::path& path) {
  const auto text = readWholeFile(path);
  if (!text) {
    throw ConfigError(path.string() + ": no such file or not readable");
  }
  return parse(*text, path.string());
}

template <typename T>
const T& ScriptedOperator::take(std::vector<T>& answers, std::size_t& next) {
  const T& answer = answers[std::min(next, answers.size() - 1)];
  ++next;
  return answer;
}

void ScriptedOperator::show(const std::string& step, const std::string& instruction) {
  if (echo_) {
    std::cerr << "[" << step << "] " << instruction << "\n";
  }
}

bool ScriptedOperator::ready(const std::string& what) {
  const std::string& a = take(ready_, next_ready_);
  transcript_.push_back("ready: " + a + " (" + what + ")");
  return a == "auto";
}

FallChoice ScriptedOperator::afterFall(const std::string& what, int falls) {
  const FallChoice c =
      after_fall_[std::min(std::size_t(std::max(falls, 1)) - 1, after_fall_.size() - 1)];
  transcript_.push_back(std::string("after_fall: ") +
                        (c == FallChoice::kRetry           ? "retry"
                         : c == FallChoice::kScoreAsFallen ? "fallen"
                                                           : "discard") +
                        " (" + what + ")");
  show("operator", transcript_.back());
  return c;
}

ProblemChoice ScriptedOperator::afterProblem(const std::string& what) {
  const ProblemChoice c = take(after_problem_, next_problem_);
  transcript_.push_back(std::string("after_problem: ") +
                        (c == ProblemChoice::kResume ? "resume" : "stop") + " (" + what + ")");
  show("operator", transcript_.back());
  return c;
}

std::optional<double> ScriptedOperator::measuredDistanceM(const std::string& what) {
  if (distance_m_.empty()) {
    transcript_.push_back("distance_m: none (" + what + ")");
    return std::nullopt;
  }
  const double d = take(distance_m_, next_distance_);
  transcript_.push_back("distance_m: " + std::to_string(d) + " (" + what + ")");
  return d;
}

}  // namespace dyret::hw
