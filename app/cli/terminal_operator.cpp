#include "app/cli/terminal_operator.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace dyret::cli {

namespace {

/// One answer line; nullopt at the end of input.
std::optional<std::string> ask(const std::string& question) {
  std::cerr << question << std::flush;
  std::string line;
  if (!std::getline(std::cin, line)) {
    std::cerr << "\n";
    return std::nullopt;
  }
  return line;
}

}  // namespace

void TerminalOperator::show(const std::string& step, const std::string& instruction) {
  std::cerr << "\n[" << step << "] " << instruction << std::flush;
}

bool TerminalOperator::ready(const std::string& what) {
  const auto a = ask("\n" + what + ": robot on the track? Enter = ready, s = stop: ");
  return a && *a != "s";
}

hw::FallChoice TerminalOperator::afterFall(const std::string& what, int falls) {
  for (;;) {
    const auto a = ask("\nFALL " + std::to_string(falls) + " of this individual (" + what +
                       ")\nreset the robot, then r = retry, f = score as fallen, d = discard: ");
    if (!a || *a == "d")
      return hw::FallChoice::kDiscard;
    if (*a == "r" || a->empty())
      return hw::FallChoice::kRetry;
    if (*a == "f")
      return hw::FallChoice::kScoreAsFallen;
  }
}

hw::ProblemChoice TerminalOperator::afterProblem(const std::string& what) {
  for (;;) {
    const auto a = ask("\nPAUSED (" + what + ")\nfix it, then Enter = resume, s = stop: ");
    if (!a || *a == "s")
      return hw::ProblemChoice::kStop;
    if (a->empty() || *a == "r")
      return hw::ProblemChoice::kResume;
  }
}

std::optional<double> TerminalOperator::measuredDistanceM(const std::string& what) {
  for (;;) {
    const auto a = ask("\n" + what + ": distance walked (m), empty = not scored: ");
    if (!a || a->empty())
      return std::nullopt;
    char* end = nullptr;
    const double d = std::strtod(a->c_str(), &end);
    if (end != a->c_str() && *end == '\0' && d >= 0.0 && d < 100.0)
      return d;
    std::cerr << "'" << *a << "' is not a distance in metres (0..100)";
  }
}

}  // namespace dyret::cli
