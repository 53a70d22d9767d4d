#include "turmell/ui/RegistrationWizard.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QWizardPage>
#include <algorithm>
#include <cmath>
#include <vector>

#include "SteadyReadingPage.h"
#include "WizardParts.h"
#include "turmell/kinematics/AnkleModel.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/PlatformView.h"

namespace turmell::ui {

namespace {

QString num(double v, int decimals = 1) { return formatNumber(v, decimals); }

// The wires of module A, in profile order.
std::vector<int> moduleAWires(const device::DeviceProfile& profile) {
  std::vector<int> out;
  for (int i = 0; i < device::kSensorCount; ++i) {
    if (profile.sensors[std::size_t(i)].module == 'A') out.push_back(i);
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

class RegistrationIntroPage : public QWizardPage {
 public:
  explicit RegistrationIntroPage(RegistrationWizard* wizard) : QWizardPage(wizard) {
    setTitle(RegistrationWizard::tr("Anatomical registration"));
    setSubTitle(
        RegistrationWizard::tr("The malleoli give the first estimate of the ankle axes "
                               "and the sagittal plane."));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(wizard::wrapped(
        RegistrationWizard::tr(
            "<ol><li>Fix the shank to the base and the foot to the platform with the straps."
            "</li><li>Detach the reference point from module A's apex: module A's three wires "
            "now end at its tip, whose position the device trilaterates.</li>"
            "<li>You will touch the most medial, then the most lateral malleolus point with "
            "the tip and hold it still while it is recorded.</li>"
            "<li>Finally re-attach the reference point to the platform; the wizard checks that "
            "all seven wires fit the platform again.</li></ol>"),
        this));
    auto* picture = new TipPlacementPicture(TipPlacementPicture::Target::Both, this);
    layout->addWidget(picture, 0, Qt::AlignHCenter);
    layout->addWidget(wizard::wrapped(picture->caption(), this));
    if (wizard->source().simulated()) {
      layout->addWidget(
          wizard::wrapped(RegistrationWizard::tr("Simulated device: the wizard places the "
                                                 "simulated reference tip for you."),
                          this));
    }
    layout->addStretch(1);
  }
};

// ---------------------------------------------------------------------------------------------

class RegistrationTipPage : public SteadyReadingPage {
 public:
  RegistrationTipPage(RegistrationWizard* wizard, RegistrationOutcome& outcome, bool medial)
      : SteadyReadingPage(wizard, wizard->source()),
        m_wizard(wizard),
        m_outcome(outcome),
        m_medial(medial) {
    setTitle(medial ? RegistrationWizard::tr("Most medial malleolus point (MMP)")
                    : RegistrationWizard::tr("Most lateral malleolus point (MLP)"));
    setSubTitle(medial ? RegistrationWizard::tr("Place the reference tip on the most medial "
                                                "point of the medial malleolus and hold it "
                                                "still.")
                       : RegistrationWizard::tr("Place the reference tip on the most lateral "
                                                "point of the lateral malleolus and hold it "
                                                "still."));
    auto* layout = new QVBoxLayout(this);
    m_record = actionButton(
        medial ? RegistrationWizard::tr("&Record MMP") : RegistrationWizard::tr("&Record MLP"),
        QStringLiteral("recordTip"));
    m_redo = actionButton(RegistrationWizard::tr("Re&do"), QStringLiteral("redoTip"));
    m_steady = addSteadyRow(layout, QStringLiteral("tipSteady"), {m_record, m_redo});
    m_point = wizard::wrapped(QString(), this);
    m_point->setObjectName(QStringLiteral("tipPoint"));
    QFont big = m_point->font();
    big.setPointSizeF(big.pointSizeF() * 1.2);
    m_point->setFont(big);
    layout->addWidget(m_point);
    m_status = wizard::wrapped(QString(), this);
    m_status->setObjectName(QStringLiteral("tipStatus"));
    layout->addWidget(m_status);
    auto* picture = new TipPlacementPicture(
        medial ? TipPlacementPicture::Target::Medial : TipPlacementPicture::Target::Lateral, this);
    layout->addWidget(picture, 0, Qt::AlignHCenter);
    auto* caption = wizard::wrapped(picture->caption(), this);
    caption->setAlignment(Qt::AlignHCenter);
    layout->addWidget(caption);
    layout->addStretch(1);
    connect(m_record, &QPushButton::clicked, this, [this] { record(); });
    connect(m_redo, &QPushButton::clicked, this, [this] { redo(); });
  }

  void initializePage() override {
    if (!m_medial) recomputeRegistration();  // the MMP may have been redone meanwhile
    m_wizard->source().simulateTip(m_medial ? SimulatedTip::Mmp : SimulatedTip::Mlp);
    m_wizard->source().start();
    forgetReading();
    showTip();
    updateSteady();
    m_record->setFocus();
  }

  bool isComplete() const override {
    const auto& tip = this->tip();
    if (!tip || !tip->ok()) return false;
    if (!m_medial) return m_outcome.registration && m_outcome.registration->ok;
    return true;
  }

 private:
  void readingChanged() override { updateSteady(); }

  std::optional<analysis::ReferenceTip>& tip() {
    return m_medial ? m_outcome.mmpTip : m_outcome.mlpTip;
  }
  const std::optional<analysis::ReferenceTip>& tip() const {
    return m_medial ? m_outcome.mmpTip : m_outcome.mlpTip;
  }

  bool steady() const {
    if (!reading()) return false;
    for (int i : moduleAWires(m_wizard->profile())) {
      if (!reading()->steady[std::size_t(i)]) return false;
    }
    return true;
  }

  void updateSteady() {
    const bool s = steady();
    if (!reading() || reading()->samples == 0) {
      m_steady->setText(RegistrationWizard::tr("Waiting for readings…"));
      m_steady->setStyleSheet(QString::fromLatin1(kWait));
    } else {
      m_steady->setText(s ? RegistrationWizard::tr("● Module A's wires steady")
                          : RegistrationWizard::tr("○ Not steady yet: hold the tip still"));
      m_steady->setStyleSheet(QString::fromLatin1(s ? kOk : kWait));
    }
    m_record->setEnabled(s && !tip());
    m_redo->setEnabled(tip().has_value());
  }

  void record() {
    if (!steady()) return;
    const device::WireLengths lengths = m_wizard->profile().lengthsFromCounts(reading()->counts);
    tip() = analysis::trilaterateReferenceTip(m_wizard->profile(), lengths, 'A');
    if (m_medial) {
      m_outcome.registration.reset();
    } else {
      recomputeRegistration();
    }
    showTip();
    updateSteady();
    emit completeChanged();
  }

  void recomputeRegistration() {
    m_outcome.registration.reset();
    if (m_outcome.mlpTip && m_outcome.mlpTip->ok() && m_outcome.mmpTip && m_outcome.mmpTip->ok()) {
      m_outcome.registration = analysis::computeRegistration(
          m_outcome.mmpTip->tip_base_mm, m_outcome.mlpTip->tip_base_mm, m_wizard->anthropometry());
    }
  }

  void redo() {
    tip().reset();
    m_outcome.registration.reset();
    m_wizard->source().start();
    forgetReading();
    showTip();
    updateSteady();
    emit completeChanged();
    m_record->setFocus();
  }

  // What a failed tip means, in the user's language (the core's reason adds the numbers).
  static QString tipRefusal(analysis::TipStatus status) {
    using S = analysis::TipStatus;
    switch (status) {
      case S::SpheresDoNotMeet:
        return RegistrationWizard::tr("the three wire spheres do not meet");
      case S::NonFiniteLength:
        return RegistrationWizard::tr("a wire length is not a number");
      case S::Degenerate:
      case S::NotThreeWires:
        return RegistrationWizard::tr("module A's wires cannot locate a tip");
      case S::AboveBase:
        return RegistrationWizard::tr("the tip would lie above the base");
      case S::Ok:
        break;
    }
    return QString();
  }

  void showTip() {
    const QString name = m_medial ? RegistrationWizard::tr("MMP") : RegistrationWizard::tr("MLP");
    const auto& t = tip();
    m_status->setStyleSheet(QString());
    if (!t) {
      m_point->setText(RegistrationWizard::tr("%1: not recorded yet").arg(name));
      m_status->clear();
      return;
    }
    if (!t->ok()) {
      m_point->setText(RegistrationWizard::tr("%1: no point").arg(name));
      m_status->setText(RegistrationWizard::tr("Refused: %1 (%2). Check that module A's three "
                                               "wires run freely to the tip, then press Redo.")
                            .arg(tipRefusal(t->status), t->reason));
      m_status->setStyleSheet(QString::fromLatin1(kBad));
      return;
    }
    m_point->setText(RegistrationWizard::tr("%1 = %2 mm (base frame)")
                         .arg(name, formatVector(t->tip_base_mm, 1)));
    if (m_medial) {
      m_status->setText(RegistrationWizard::tr("Recorded."));
      m_status->setStyleSheet(QString::fromLatin1(kOk));
      return;
    }
    const auto& r = m_outcome.registration;
    if (r && !r->ok) {
      m_status->setText(RegistrationWizard::tr("Refused: %1. Check both points (go Back for the "
                                               "MMP) and record again.")
                            .arg(r->reason));
      m_status->setStyleSheet(QString::fromLatin1(kBad));
    } else if (r) {
      QString text = RegistrationWizard::tr("Recorded. Malleoli %1 mm apart.")
                         .arg(num(r->malleolarDistance_mm));
      if (!r->setupWarning.isEmpty()) text += QStringLiteral(" ") + r->setupWarning;
      m_status->setText(text);
      m_status->setStyleSheet(QString::fromLatin1(r->setupWarning.isEmpty() ? kOk : kWait));
    }
  }

  RegistrationWizard* m_wizard;
  RegistrationOutcome& m_outcome;
  bool m_medial;
  QLabel* m_steady = nullptr;
  QPushButton* m_record = nullptr;
  QPushButton* m_redo = nullptr;
  QLabel* m_point = nullptr;
  QLabel* m_status = nullptr;
};

// ---------------------------------------------------------------------------------------------

class RegistrationAttachmentPage : public SteadyReadingPage {
 public:
  RegistrationAttachmentPage(RegistrationWizard* wizard, RegistrationOutcome& outcome)
      : SteadyReadingPage(wizard, wizard->source()), m_wizard(wizard), m_outcome(outcome) {
    setTitle(RegistrationWizard::tr("Platform attachment"));
    setSubTitle(
        RegistrationWizard::tr("Re-attach module A's reference point (its apex) to the "
                               "platform; the pose of all seven wires is checked."));
    auto* layout = new QVBoxLayout(this);
    m_check = actionButton(RegistrationWizard::tr("&Check attachment"),
                           QStringLiteral("checkAttachment"));
    m_steady = addSteadyRow(layout, QStringLiteral("attachSteady"), {m_check});
    m_table = new QTableWidget(0, 2, this);
    m_table->setObjectName(QStringLiteral("attachTable"));
    m_table->setHorizontalHeaderLabels(
        {RegistrationWizard::tr("Wire"), RegistrationWizard::tr("Pose residual (mm)")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->verticalHeader()->setVisible(false);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(m_table, 1);
    m_status = wizard::wrapped(QString(), this);
    m_status->setObjectName(QStringLiteral("attachStatus"));
    layout->addWidget(m_status);
    connect(m_check, &QPushButton::clicked, this, [this] { check(); });
  }

  void initializePage() override {
    m_wizard->source().simulateTip(SimulatedTip::Attached);
    m_wizard->source().start();
    forgetReading();
    updateSteady();
    m_check->setFocus();
  }

  bool isComplete() const override { return m_outcome.attachment && m_outcome.attachment->ok; }

 private:
  void readingChanged() override { updateSteady(); }
  void updateSteady() { showAllWiresSteady(m_steady, m_check); }

  void check() {
    if (!allWiresSteady()) return;
    const device::WireLengths lengths = m_wizard->profile().lengthsFromCounts(reading()->counts);
    m_outcome.attachment = analysis::checkAttachment(m_wizard->profile(), lengths);
    const analysis::AttachmentCheck& a = *m_outcome.attachment;
    m_table->setRowCount(device::kSensorCount);
    for (int i = 0; i < device::kSensorCount; ++i) {
      m_table->setItem(i, 0, wizard::cell(m_wizard->profile().sensors[std::size_t(i)].id));
      auto* r =
          wizard::cell(a.poseOk ? num(a.residuals_mm[std::size_t(i)], 2) : QStringLiteral("—"));
      if (a.poseOk && std::abs(a.residuals_mm[std::size_t(i)]) > a.tolerance_mm) {
        r->setForeground(QColor(0xb7, 0x1c, 0x1c));
      }
      m_table->setItem(i, 1, r);
    }
    if (a.ok) {
      m_status->setText(
          RegistrationWizard::tr("Attached: RMS residual %1 mm, largest %2 mm "
                                 "(limit %3 mm).")
              .arg(num(a.rms_mm, 2), num(a.maxAbsResidual_mm, 2), num(a.tolerance_mm, 1)));
      m_status->setStyleSheet(QString::fromLatin1(kOk));
    } else {
      m_status->setText(RegistrationWizard::tr("Refused: %1. Seat the reference point firmly on "
                                               "the platform and check again.")
                            .arg(a.reason));
      m_status->setStyleSheet(QString::fromLatin1(kBad));
    }
    emit completeChanged();
  }

  RegistrationWizard* m_wizard;
  RegistrationOutcome& m_outcome;
  QLabel* m_steady = nullptr;
  QPushButton* m_check = nullptr;
  QTableWidget* m_table = nullptr;
  QLabel* m_status = nullptr;
};

// ---------------------------------------------------------------------------------------------

class RegistrationResultPage : public QWizardPage {
 public:
  RegistrationResultPage(RegistrationWizard* wizard, RegistrationOutcome& outcome)
      : QWizardPage(wizard), m_wizard(wizard), m_outcome(outcome) {
    setTitle(RegistrationWizard::tr("Initial axes"));
    setSubTitle(
        RegistrationWizard::tr("A first estimate of the talocrural (TC) and subtalar (ST) "
                               "axes from the malleoli and average anatomy; the fit of the "
                               "captured trials refines them."));
    auto* layout = new QHBoxLayout(this);
    auto* left = new QVBoxLayout;
    m_text = wizard::wrapped(QString(), this);
    m_text->setObjectName(QStringLiteral("registrationResult"));
    m_text->setTextInteractionFlags(Qt::TextSelectableByMouse);
    left->addWidget(m_text);
    m_error = wizard::wrapped(QString(), this);
    m_error->setObjectName(QStringLiteral("storeError"));
    m_error->setStyleSheet(QString::fromLatin1(kBad));
    left->addWidget(m_error);
    left->addStretch(1);
    layout->addLayout(left, 2);
    m_view = new PlatformView(this);
    m_view->setObjectName(QStringLiteral("registrationView"));
    m_view->setMinimumSize(380, 320);
    m_view->setCameraPreset(Scene3DWidget::CameraPreset::Frontal);
    layout->addWidget(m_view, 3);
  }

  PlatformView* view() const { return m_view; }

  void initializePage() override {
    const analysis::RegistrationResult& r = *m_outcome.registration;
    const analysis::MalleolarEstimate& e = r.estimate;
    const kinematics::AnkleModel model(m_wizard->anthropometry());
    m_outcome.tcInitial = AxisLine{e.r1, e.omega1.normalized()};
    m_outcome.stInitial = AxisLine{e.r2, model.stAxisAt(0.0).direction.normalized()};
    m_text->setText(RegistrationWizard::tr(
                        "<table cellpadding=3>"
                        "<tr><td>MMP</td><td>%1 mm</td></tr><tr><td>MLP</td><td>%2 mm</td></tr>"
                        "<tr><td><b>TC</b> point from the MLP (M1)</td><td>%3 mm</td></tr>"
                        "<tr><td><b>TC</b> point from the MMP (M2)</td><td>%4 mm</td></tr>"
                        "<tr><td><b>TC</b> point on the sagittal plane (r1)</td><td>%5 mm</td></tr>"
                        "<tr><td><b>TC</b> direction ω1</td><td>%6</td></tr>"
                        "<tr><td><b>ST</b> point (r2, average anatomy)</td><td>%7 mm</td></tr>"
                        "<tr><td><b>ST</b> direction (model)</td><td>%8</td></tr>"
                        "<tr><td>Sagittal plane</td><td>through %9 mm, normal %10</td></tr>"
                        "<tr><td>Malleoli apart</td><td>%11 mm</td></tr></table>")
                        .arg(formatVector(r.mmp_base_mm, 1), formatVector(r.mlp_base_mm, 1),
                             formatVector(e.M1, 1), formatVector(e.M2, 1), formatVector(e.r1, 1),
                             formatVector(m_outcome.tcInitial->direction, 3), formatVector(e.r2, 1),
                             formatVector(m_outcome.stInitial->direction, 3),
                             formatVector(r.sagittalPoint_base_mm, 1))
                        .arg(formatVector(r.sagittalNormal_base, 3), num(r.malleolarDistance_mm)));

    PlatformViewState s = RegistrationWizard::baseViewState(m_wizard->profile());
    if (m_outcome.attachment && m_outcome.attachment->poseOk) {
      const kinematics::PlatformPoints& v = m_outcome.attachment->vertices_base;
      s.platform_base_mm = std::array<Eigen::Vector3d, 4>{v.A, v.B, v.C, v.PM};
      for (std::size_t i = 0; i < s.wires.size(); ++i) {
        s.wires[i].end_base_mm = device::vertexOf(v, m_wizard->profile().sensors[i].vertex);
      }
    }
    s.mmp_base_mm = r.mmp_base_mm;
    s.mlp_base_mm = r.mlp_base_mm;
    s.showSagittalPlane = true;
    s.tcAxis = m_outcome.tcInitial;
    s.stAxis = m_outcome.stInitial;
    m_view->setState(s);
    m_view->flush();
    m_error->clear();
  }

  bool validatePage() override {
    QString error;
    if (!m_wizard->store(&error)) {
      m_error->setText(
          RegistrationWizard::tr("The registration could not be stored: %1").arg(error));
      return false;
    }
    return true;
  }

 private:
  RegistrationWizard* m_wizard;
  RegistrationOutcome& m_outcome;
  QLabel* m_text = nullptr;
  QLabel* m_error = nullptr;
  PlatformView* m_view = nullptr;
};

// ---------------------------------------------------------------------------------------------

RegistrationWizard::RegistrationWizard(CalibrationSource& source, device::DeviceProfile profile,
                                       kinematics::Anthropometry anthropometry, QWidget* parent)
    : QWizard(parent),
      m_source(source),
      m_profile(std::move(profile)),
      m_anthropometry(anthropometry),
      m_outcome(std::make_unique<RegistrationOutcome>()) {
  qRegisterMetaType<acquisition::SteadyReading>();
  setObjectName(QStringLiteral("registrationWizard"));
  setWindowTitle(tr("Register the malleoli"));
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnStartPage);
  setPage(IntroPageId, new RegistrationIntroPage(this));
  setPage(MmpPageId, new RegistrationTipPage(this, *m_outcome, true));
  setPage(MlpPageId, new RegistrationTipPage(this, *m_outcome, false));
  setPage(AttachmentPageId, new RegistrationAttachmentPage(this, *m_outcome));
  setPage(ResultPageId, new RegistrationResultPage(this, *m_outcome));
  resize(1000, 680);
  m_source.start();
  connect(this, &QDialog::finished, this, [this] {
    m_source.simulateTip(SimulatedTip::Attached);
    m_source.stop();
  });
}

RegistrationWizard::~RegistrationWizard() = default;

void RegistrationWizard::setRecords(storage::ClinicalRecords* records, qint64 sessionId) {
  m_records = records;
  m_sessionId = sessionId;
}

const RegistrationOutcome& RegistrationWizard::outcome() const { return *m_outcome; }

PlatformView* RegistrationWizard::platformView() const {
  return static_cast<RegistrationResultPage*>(page(ResultPageId))->view();
}

PlatformViewState RegistrationWizard::baseViewState(const device::DeviceProfile& profile) {
  PlatformViewState s;
  std::array<Eigen::Vector3d, 3> sums{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                      Eigen::Vector3d::Zero()};
  std::array<int, 3> counts{0, 0, 0};
  double radius = 0.0;
  for (const device::Sensor& sensor : profile.sensors) {
    const auto m = std::size_t(std::clamp(sensor.module - 'A', 0, 2));
    sums[m] += sensor.anchor_base_mm;
    ++counts[m];
    radius = std::max(radius, sensor.anchor_base_mm.head<2>().norm());
    WireState w;
    w.id = sensor.id;
    w.exit_base_mm = sensor.anchor_base_mm;
    w.end_base_mm = sensor.anchor_base_mm;
    s.wires.push_back(w);
  }
  for (std::size_t m = 0; m < 3; ++m) {
    if (counts[m] > 0) s.moduleCentres_base_mm[m] = sums[m] / counts[m];
  }
  s.baseRadius_mm = radius + 50.0;
  return s;
}

bool RegistrationWizard::store(QString* error) {
  if (m_records) {
    storage::Registration r;
    r.sessionId = m_sessionId;
    r.mmp_mm = m_outcome->registration->mmp_base_mm;
    r.mlp_mm = m_outcome->registration->mlp_base_mm;
    r.registeredAt = QDateTime::currentDateTimeUtc();
    const storage::WriteResult w = m_records->addRegistration(r);
    if (!w) {
      *error = w.error;
      return false;
    }
    m_outcome->registrationId = w.id;
  }
  emit registrationStored(*m_outcome);
  return true;
}

}  // namespace turmell::ui
