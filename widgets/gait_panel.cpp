#include "widgets/gait_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>

#include "engine/gait/gait_fields.h"

namespace dyret {

namespace {
constexpr int kSteps = 1000;

/// A spin box that takes what is typed when Enter is pressed or focus leaves; a value out of
/// range is then clamped to the nearest bound and says so (clamped()).
class CommittingSpinBox : public QDoubleSpinBox {
 public:
  using QDoubleSpinBox::QDoubleSpinBox;
  std::function<void(double typed, double used)> clamped;

  // A number out of range may be typed (it is clamped on commit, with a note); the base class
  // would refuse the keystroke silently.
  QValidator::State validate(QString& input, int& pos) const override {
    const QValidator::State state = QDoubleSpinBox::validate(input, pos);
    if (state != QValidator::Invalid)
      return state;
    bool ok = false;
    QString number = input;
    locale().toDouble(number.remove(prefix()).remove(suffix()).trimmed(), &ok);
    return ok ? QValidator::Intermediate : QValidator::Invalid;
  }

  void fixup(QString& input) const override {
    QString number = input;
    number.remove(prefix()).remove(suffix());
    bool ok = false;
    const double typed = locale().toDouble(number.trimmed(), &ok);
    if (ok && (typed < minimum() || typed > maximum())) {
      const double used = std::clamp(typed, minimum(), maximum());
      input = textFromValue(used);
      if (clamped)
        clamped(typed, used);
      return;
    }
    QDoubleSpinBox::fixup(input);
  }
};

QString unitSuffix(const GaitField& f) {
  if (f.key == "lift_duration")
    return " of period";
  if (f.unit.empty())
    return " ×";
  return " " + QString::fromUtf8(f.unit.data(), int(f.unit.size()));
}

int toSlider(const GaitField& f, double v) {
  return int(std::lround((v - f.min) / (f.max - f.min) * kSteps));
}
double fromSlider(const GaitField& f, int s) {
  return f.min + (f.max - f.min) * s / kSteps;
}
}  // namespace

GaitPanel::GaitPanel(QWidget* parent)
    : QWidget(parent),
      controller_(new QComboBox(this)),
      complexity_(new QSlider(Qt::Horizontal, this)) {
  controller_->addItem(tr("High-level (P1-P3)"), "high_level");
  controller_->addItem(tr("Variable complexity (P4)"), "variable_complexity");
  complexity_->setRange(0, 100);
  complexity_->setValue(50);
  complexity_->setObjectName("complexity");
  complexity_->setToolTip(tr("Complexity of the variable-complexity controller's foot path "
                             "(0-100 %)"));
  auto* layout = new QVBoxLayout(this);
  auto* top = new QFormLayout;
  top->addRow(tr("Controller"), controller_);
  // The complexity is the variable-complexity controller's only: shown with it, with its value.
  complexity_row_ = new QWidget(this);
  auto* complexity_layout = new QHBoxLayout(complexity_row_);
  complexity_layout->setContentsMargins(0, 0, 0, 0);
  complexity_value_ = new QLabel(complexity_row_);
  complexity_value_->setMinimumWidth(50);
  complexity_layout->addWidget(complexity_, 1);
  complexity_layout->addWidget(complexity_value_);
  complexity_label_ = new QLabel(tr("Complexity"), this);
  top->addRow(complexity_label_, complexity_row_);
  layout->addLayout(top);
  fields_widget_ = new QWidget(this);
  fields_layout_ = new QFormLayout(fields_widget_);
  fields_layout_->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(fields_widget_);
  note_ = new QLabel(this);
  note_->setObjectName("note");
  note_->setWordWrap(true);
  note_->setStyleSheet("color: #b9770e;");
  note_->hide();
  layout->addWidget(note_);
  layout->addStretch(1);

  connect(controller_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    const bool high = controller_->itemData(index).toString() == "high_level";
    if (high == std::holds_alternative<HighLevelGait>(gait_)) {
      return;
    }
    gait_ = high ? GaitParams{HighLevelGait{}} : GaitParams{VariableComplexityGait{}};
    last_edited_ = "controller";
    rebuild();
    emit gaitChanged(gait_);
  });
  connect(complexity_, &QSlider::valueChanged, this, [this](int v) {
    complexity_value_->setText(QString("%1 %").arg(v));
    emit complexityChanged(v / 100.0);
  });
  complexity_value_->setText(QString("%1 %").arg(complexity_->value()));
  rebuild();
}

double GaitPanel::complexity() const {
  return complexity_->value() / 100.0;
}

void GaitPanel::setGait(const GaitParams& gait) {
  const bool controller_changed = gait.index() != gait_.index();
  gait_ = gait;
  if (controller_changed) {
    rebuild();
    return;
  }
  updating_ = true;
  const auto& fields = gaitFields(gait_);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    sliders_[i]->setValue(toSlider(fields[i], gaitFieldValue(gait_, i)));
    spins_[i]->setValue(gaitFieldValue(gait_, i));
  }
  updating_ = false;
}

void GaitPanel::setFixedLiftDuration(std::optional<double> lift) {
  if (lift == fixed_lift_duration_)
    return;
  fixed_lift_duration_ = lift;
  rebuild();
}

void GaitPanel::rebuild() {
  updating_ = true;
  controller_->setCurrentIndex(std::holds_alternative<HighLevelGait>(gait_) ? 0 : 1);
  const bool variable = std::holds_alternative<VariableComplexityGait>(gait_);
  complexity_row_->setVisible(variable);
  complexity_label_->setVisible(variable);
  while (fields_layout_->rowCount() > 0) {
    fields_layout_->removeRow(0);
  }
  sliders_.clear();
  spins_.clear();
  help_.clear();
  const auto& fields = gaitFields(gait_);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const GaitField& f = fields[i];
    auto* row = new QWidget(fields_widget_);
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    auto* slider = new QSlider(Qt::Horizontal, row);
    slider->setRange(0, kSteps);
    slider->setObjectName(QString::fromStdString(f.path()));
    auto* spin = new CommittingSpinBox(row);
    spin->setRange(f.min, f.max);
    spin->setDecimals(f.unit == "mm" ? 1 : 3);
    spin->setSingleStep((f.max - f.min) / 100.0);
    spin->setSuffix(unitSuffix(f));
    spin->setMinimumWidth(125);
    spin->setObjectName(QString::fromStdString(f.path()) + "_value");
    // Typing "1.2" gives 1.2 Hz: the value is taken on Enter or when focus leaves, not per key.
    spin->setKeyboardTracking(false);
    spin->setCorrectionMode(QAbstractSpinBox::CorrectToNearestValue);
    const QString label = QString::fromUtf8(f.label.data(), int(f.label.size()));
    spin->clamped = [this, label, suffix = unitSuffix(f)](double typed, double used) {
      showNote(tr("%1: %2 is out of range; set to %3%4")
                   .arg(label)
                   .arg(typed)
                   .arg(used)
                   .arg(suffix));
    };
    QString help = tr("%1: %2.\nRange %3 to %4%5.")
                       .arg(label, QString::fromUtf8(f.meaning.data(), int(f.meaning.size())))
                       .arg(f.min)
                       .arg(f.max)
                       .arg(unitSuffix(f));
    const bool ignored = f.key == "lift_duration" && fixed_lift_duration_.has_value();
    if (ignored) {
      help = tr("This robot's controller does not use it: it lifts each foot for %1 % of the "
                "period whatever the gait says. The value is kept for the gait file.\n\n")
                 .arg(*fixed_lift_duration_ * 100.0) +
             help;
    }
    slider->setToolTip(help);
    spin->setToolTip(help);
    help_.push_back(help);
    slider->setValue(toSlider(f, gaitFieldValue(gait_, i)));
    spin->setValue(gaitFieldValue(gait_, i));
    h->addWidget(slider, 1);
    h->addWidget(spin);
    fields_layout_->addRow(
        ignored ? tr("%1 (robot: %2 %)").arg(label).arg(*fixed_lift_duration_ * 100.0) : label,
        row);
    connect(slider, &QSlider::valueChanged, this, [this, i](int s) {
      if (!updating_) {
        fieldEdited(i, fromSlider(gaitFields(gait_)[i], s));
      }
    });
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, i](double v) {
      if (!updating_) {
        fieldEdited(i, v);
      }
    });
    sliders_.push_back(slider);
    spins_.push_back(spin);
  }
  updating_ = false;
}

void GaitPanel::fieldEdited(std::size_t index, double value) {
  last_edited_ = QString::fromStdString(gaitFields(gait_)[index].path());
  setGaitFieldValue(gait_, index, value);
  updating_ = true;
  const GaitField& f = gaitFields(gait_)[index];
  sliders_[index]->setValue(toSlider(f, value));
  spins_[index]->setValue(value);
  updating_ = false;
  emit gaitChanged(gait_);
}

void GaitPanel::markProblems(const std::set<std::string>& paths,
                             const std::map<std::string, std::string>& reasons) {
  const auto& fields = gaitFields(gait_);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const bool bad =
        paths.count(fields[i].path()) > 0 || paths.count(std::string(fields[i].key)) > 0;
    sliders_[i]->setStyleSheet(bad ? "QSlider::handle:horizontal { background: #d03030; }"
                                   : QString());
    spins_[i]->setStyleSheet(bad ? "color: #d03030;" : QString());
    // A red mark says which check failed, with its numbers, above the parameter's help.
    QString tip = help_[i];
    if (bad) {
      auto reason = reasons.find(fields[i].path());
      if (reason == reasons.end())
        reason = reasons.find(std::string(fields[i].key));
      tip = (reason != reasons.end() ? QString::fromStdString(reason->second)
                                     : tr("This parameter is part of a failed check (Feasibility)")) +
            "\n\n" + tip;
    }
    sliders_[i]->setToolTip(tip);
    spins_[i]->setToolTip(tip);
  }
}

void GaitPanel::showNote(const QString& text) {
  note_->setText(text);
  note_->setVisible(!text.isEmpty());
  emit note(text);
}

QString GaitPanel::noteText() const {
  return note_->isHidden() ? QString() : note_->text();
}

QSlider* GaitPanel::slider(const std::string& path) const {
  const auto& fields = gaitFields(gait_);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].path() == path) {
      return sliders_[i];
    }
  }
  return nullptr;
}

QDoubleSpinBox* GaitPanel::spinBox(const std::string& path) const {
  const auto& fields = gaitFields(gait_);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].path() == path) {
      return spins_[i];
    }
  }
  return nullptr;
}

}  // namespace dyret
