#include "app/workbench/panel_operator.h"

namespace dyret {

void PanelOperator::show(const std::string& step, const std::string& instruction) {
  emit stepChanged(QString::fromStdString(step), QString::fromStdString(instruction));
}

std::optional<hw::OperatorAnswer> PanelOperator::ask(Question question, const std::string& what) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (cancelled_) {
    return std::nullopt;
  }
  pending_ = question;
  answer_.reset();
  lock.unlock();
  emit asked(int(question), QString::fromStdString(what));
  lock.lock();
  answered_.wait(lock, [this] { return answer_.has_value() || cancelled_; });
  pending_ = Question::kNone;
  if (cancelled_) {
    return std::nullopt;
  }
  return answer_;
}

using Answer = hw::OperatorAnswer::Kind;

bool PanelOperator::ready(const std::string& what) {
  const auto a = ask(Question::kReady, what);
  return a && a->kind == Answer::kReady;
}

hw::FallChoice PanelOperator::afterFall(const std::string& what, int falls) {
  const auto a = ask(Question::kFall, what + " (fall " + std::to_string(falls) + ")");
  if (a && a->kind == Answer::kRetry)
    return hw::FallChoice::kRetry;
  if (a && a->kind == Answer::kScoreAsFallen)
    return hw::FallChoice::kScoreAsFallen;
  return hw::FallChoice::kDiscard;
}

hw::ProblemChoice PanelOperator::afterProblem(const std::string& what) {
  const auto a = ask(Question::kProblem, what);
  return a && a->kind == Answer::kResume ? hw::ProblemChoice::kResume : hw::ProblemChoice::kStop;
}

std::optional<double> PanelOperator::measuredDistanceM(const std::string& what) {
  const auto a = ask(Question::kDistance, what);
  if (!a || a->kind != Answer::kDistance || !(a->distance_m >= 0.0 && a->distance_m < 100.0))
    return std::nullopt;
  return a->distance_m;
}

void PanelOperator::answer(const hw::OperatorAnswer& answer) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pending_ == Question::kNone)
      return;
    answer_ = answer;
  }
  answered_.notify_all();
}

void PanelOperator::cancel() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
  }
  answered_.notify_all();
}

void PanelOperator::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  cancelled_ = false;
  answer_.reset();
}

PanelOperator::Question PanelOperator::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_;
}

}  // namespace dyret
