#pragma once

#include <QString>

namespace dyret {

/// What the evolution dock's status line says of a run file.
struct RunFileSummary {
  QString file_name;
  qint64 evaluations{0};
  int generations_done{0};
  int generations_planned{0};
  double final_hypervolume{0.0};
  bool finished{false};
  bool walks{false};  ///< a DyRET run (its gaits walk in a physics engine), not a test problem
  /// The process writing the run, when another one does ("pid 12 on lab-pc"); empty if none.
  QString writer;
  QString writer_detail;  ///< with when it started and its last heartbeat
};

}  // namespace dyret
