#pragma once

#include <QObject>
#include <QString>
#include <condition_variable>
#include <mutex>
#include <optional>

#include "engine/hw/operator.h"

namespace dyret {

/// The operator behind the supervisor panel. The supervisor's thread asks and waits; the GUI
/// thread is told by a queued signal and answers with answer(). cancel() answers every question,
/// now and later, with kStop (the window closes, the run is stopped).
class PanelOperator : public QObject, public hw::Operator {
  Q_OBJECT

 public:
  enum class Question { kNone, kReady, kFall, kProblem, kDistance };

  // hw::Operator, called on the supervisor's thread.
  void show(const std::string& step, const std::string& instruction) override;
  bool ready(const std::string& what) override;
  hw::FallChoice afterFall(const std::string& what, int falls) override;
  hw::ProblemChoice afterProblem(const std::string& what) override;
  std::optional<double> measuredDistanceM(const std::string& what) override;

  /// The GUI's answer to the pending question; ignored when nothing is asked.
  void answer(const hw::OperatorAnswer& answer);
  void cancel();
  void reset();
  Question pending() const;

 signals:
  void stepChanged(const QString& step, const QString& instruction);
  /// A question waits for an answer (kind as Question, what it is about).
  void asked(int question, const QString& what);

 private:
  /// Asks and blocks until answered; nullopt when cancelled.
  std::optional<hw::OperatorAnswer> ask(Question question, const std::string& what);

  mutable std::mutex mutex_;
  std::condition_variable answered_;
  Question pending_{Question::kNone};
  std::optional<hw::OperatorAnswer> answer_;
  bool cancelled_{false};
};

}  // namespace dyret
