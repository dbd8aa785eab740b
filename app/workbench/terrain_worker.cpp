#include "app/workbench/terrain_worker.h"

#include "engine/adaptation/course_comparison.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/io/course_file.h"
#include "engine/io/robot_revision_file.h"
#include "engine/io/surface_file.h"
#include "engine/model/urdf_loader.h"

namespace dyret {

void TerrainWorker::walkBaseline(const QString& surfaces, int seeds, const QString& out,
                                 int threads) {
  try {
    BaselinePlan plan;
    plan.robot = resolveRobotRevision("dyret-2019");
    plan.protocol = *findProtocol("final");
    plan.seeds = seeds;
    for (const std::string& name : splitOnCommas(surfaces.toStdString())) {
      plan.surfaces.push_back(resolveSurface(name, "surfaces"));
    }
    const RobotModel model = loadRobotModel(plan.robot.urdfPath());
    const auto store = BaselineStore::createOrResume(out.toStdString(), baselineManifest(plan));
    int walked = 0, total = 0;
    runBaseline(
        *store, model, plan, threads,
        [&](int done, int all) {
          walked = done;
          total = all;
          emit baselineProgress(done, all);
        },
        &stop_);
    emit baselineFinished(out, walked == total);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

void TerrainWorker::adapt(const QString& baseline, const QString& course_name, int policy,
                          qint64 seed) {
  try {
    const auto course =
        std::make_shared<const Course>(resolveCourse(course_name.toStdString(), "course"));
    const auto store = BaselineStore::open(baseline.toStdString());
    const std::vector<BaselineWalk> walks = store->walks();
    const BaselinePlan plan = planOfBaseline(store->manifest(), baseline.toStdString());
    const auto start = bestStaticCell(walks);
    if (!start) {
      throw Error(baseline.toStdString() + ": no cell walked every surface upright");
    }
    const RobotModel model = loadRobotModel(plan.robot.urdfPath());
    const auto chosen = static_cast<AdaptationPolicy>(policy);
    OracleCells oracle;
    if (chosen == AdaptationPolicy::kOracle) {
      oracle = oracleCells(model, plan, walks, course->surfaces(), 1);
    }
    AdaptationSettings settings = adaptationSettingsFor(plan);
    settings.course_length_m = course->lengthM();
    emit adaptationStarted(QString::fromStdString(course->name), course->lengthM(), start->index());
    SimulatedCourseWalker walker(model, plan.robot, course, static_cast<std::uint64_t>(seed));
    const AdaptationRun run = runAdaptation(
        walker, chosen, *start, baselineModel(walks), oracle, settings, model.totalMassKg(),
        [this](const AdaptationIteration& it) { emit iterationDone(it); }, &stop_);
    const QString cot = run.cost_of_transport ? QString::number(*run.cost_of_transport, 'f', 3)
                                              : QStringLiteral("-");
    emit adaptationFinished(tr("%1 on %2: %3 m in %4 s, %5 falls, cost of transport %6%7")
                                .arg(QString::fromStdString(std::string(policyName(chosen))))
                                .arg(QString::fromStdString(course->name))
                                .arg(run.distance_m, 0, 'f', 2)
                                .arg(run.duration_s, 0, 'f', 0)
                                .arg(run.falls)
                                .arg(cot)
                                .arg(run.completed ? QString() : tr(" (stopped before the end)")));
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

}  // namespace dyret
