// The new-run form: a preset as the base, the common fields changed, the resulting config
// checked by the engine's reader; bad choices keep the form open with a message.
#include "app/workbench/new_run_dialog.h"

#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QtTest>

#include "engine/evo/experiment_fields.h"
#include "engine/io/experiment_config.h"

class NewRunDialogTest : public QObject {
  Q_OBJECT

 private slots:
  void theFormChangesTheBaseConfig() {
    const QString dir = QDir::tempPath() + "/dyret-test-new-run-form";
    QDir(dir).removeRecursively();
    dyret::NewRunDialog form(dir);
    QVERIFY(form.setBase(DYRET_RESOURCE_DIR_FOR_TESTS "/experiments/p4-complexity-05.yaml"));
    form.populationBox()->setValue(6);
    form.generationsBox()->setValue(3);
    form.seedBox()->setValue(42);
    form.accept();
    QCOMPARE(form.result(), int(QDialog::Accepted));
    const dyret::ExperimentConfig c =
        dyret::parseExperimentConfig(form.configText().toStdString(), "form");
    QCOMPARE(c.resolvedPopulation(), 6);
    QCOMPARE(c.generations, 3);
    QCOMPARE(c.seed, std::uint64_t(42));
    QCOMPARE(c.genome.controller, dyret::DyretGenome::Controller::kVariableComplexity);
    QVERIFY(form.runPath().startsWith(dir + "/p4-complexity-05-"));
    QVERIFY(QDir(dir).exists());
  }

  void theFieldsFollowTheExperimentsFieldTable() {
    dyret::NewRunDialog form(QDir::tempPath() + "/dyret-test-new-run-table");
    const auto& fields = dyret::experimentFields();
    const auto* voltage = dyret::findField(fields, "voltage");
    const auto boxes = form.findChildren<QDoubleSpinBox*>();
    QCOMPARE(boxes.size(), 1);
    QCOMPARE(boxes[0]->minimum(), voltage->min);
    QCOMPARE(boxes[0]->maximum(), voltage->max);
    QCOMPARE(boxes[0]->suffix(), QString(" V"));
    QCOMPARE(double(form.generationsBox()->maximum()), dyret::findField(fields, "generations")->max);
    QCOMPARE(double(form.populationBox()->minimum()), dyret::findField(fields, "population")->min);
    // The labels are the table's.
    QStringList labels;
    for (const QLabel* label : form.findChildren<QLabel*>()) labels << label->text();
    QVERIFY2(labels.contains("Voltage") && labels.contains("Seed"), qPrintable(labels.join("|")));
  }

  void anExistingRunFileIsNotOverwritten() {
    const QString dir = QDir::tempPath() + "/dyret-test-new-run-form-exists";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    QFile existing(dir + "/run.db");
    QVERIFY(existing.open(QIODevice::WriteOnly));
    existing.write("data");
    existing.close();
    dyret::NewRunDialog form(dir);
    QVERIFY(form.setBase(DYRET_RESOURCE_DIR_FOR_TESTS "/experiments/p3-14v8.yaml"));
    form.findChild<QLineEdit*>()->setText(dir + "/run.db");
    form.accept();
    QVERIFY(form.result() != int(QDialog::Accepted));
    QCOMPARE(QFileInfo(dir + "/run.db").size(), qint64(4));
    bool said = false;
    for (const QLabel* label : form.findChildren<QLabel*>()) {
      said = said || label->text().contains("exists already");
    }
    QVERIFY(said);
  }

  void aBadBaseFileIsReportedByName() {
    const QString path = QDir::tempPath() + "/dyret-test-bad-experiment.yaml";
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("format: dyret-experiment/1\npopulation: many\n");
    file.close();
    dyret::NewRunDialog form(QDir::tempPath());
    QVERIFY(!form.setBase(path));
    bool said = false;
    for (const QLabel* label : form.findChildren<QLabel*>()) {
      said = said || (label->text().contains("dyret-test-bad-experiment.yaml") &&
                      label->text().contains("population"));
    }
    QVERIFY(said);
  }
};

QTEST_MAIN(NewRunDialogTest)
#include "new_run_dialog_test.moc"
