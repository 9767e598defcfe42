#include "qualityview/QualityPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "document/CoreText.h"
#include "document/GraspDocument.h"
#include "panels/Format.h"
#include "qualityview/MeasureText.h"
#include "scene/MeshTree.h"
#include "viewport/FingerStyle.h"

namespace trigrasp::widgets {

namespace {
constexpr const char* kRobustKeys[] = {"force_closure_probability", "mean", "quantile_05"};
constexpr const char* kTangentKeys[] = {"first_edge_tangent_1", "first_edge_tangent_2",
                                        "first_edge_tangent_3"};
}  // namespace

QualityPanel::QualityPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    addRow(form, "force_closure");
    for (quality::Measure m : kAllMeasures) addRow(form, quality::measureName(m));
    addRow(form, "characteristic_length");
    addRow(form, "mu");
    // Each contact's first cone edge, so that the numbers can be reproduced
    // (trigrasp-cli quality's first_edge_tangent), in its finger's colour.
    for (const char* key : kTangentKeys) addRow(form, key);
    edges_ = new QSpinBox;
    edges_->setObjectName("qualityEdges");
    edges_->setRange(quality::kMinEdges, quality::kMaxEdges);
    edges_->setValue(quality::kDefaultEdges);
    captions_["edges"] = new QLabel;
    form->addRow(captions_["edges"], edges_);
    connect(edges_, &QSpinBox::valueChanged, this, &QualityPanel::refresh);
    layout->addLayout(form);
    status_ = new QLabel;
    status_->setObjectName("qualityStatus");
    status_->setWordWrap(true);
    layout->addWidget(status_);

    // A caption and a form, not a QGroupBox: the group's spin boxes kept
    // projector mode's heights after it ended (tst_window_layout).
    robustTitle_ = new QLabel;
    robustTitle_->setObjectName("robustTitle");
    QFont bold = robustTitle_->font();
    bold.setBold(true);
    robustTitle_->setFont(bold);
    layout->addWidget(robustTitle_);
    auto* rform = new QFormLayout;
    robustMeasure_ = new QComboBox;
    robustMeasure_->setObjectName("robustMeasure");
    for (quality::Measure m : kAllMeasures) robustMeasure_->addItem(QString(), int(m));
    robustSamples_ = new QSpinBox;
    robustSamples_->setObjectName("robustSamples");
    robustSamples_->setRange(1, 100000);
    robustSamples_->setValue(100);
    robustDmu_ = new QDoubleSpinBox;
    robustDmu_->setObjectName("robustDmu");
    robustDmu_->setDecimals(3);
    robustDmu_->setRange(0.0, 10.0);
    robustDmu_->setSingleStep(0.01);
    robustDmu_->setValue(0.05);
    robustDposMm_ = new QDoubleSpinBox;
    robustDposMm_->setObjectName("robustDpos");
    robustDposMm_->setDecimals(2);
    robustDposMm_->setRange(0.0, 1000.0);
    robustDposMm_->setValue(1.0);
    robustSeed_ = new QSpinBox;
    robustSeed_->setObjectName("robustSeed");
    robustSeed_->setRange(0, 1 << 30);
    robustSeed_->setValue(1);
    QWidget* fields[] = {robustMeasure_, robustSamples_, robustDmu_, robustDposMm_, robustSeed_};
    for (int i = 0; i < 5; ++i) {
        robustCaptions_[i] = new QLabel;
        rform->addRow(robustCaptions_[i], fields[i]);
    }
    robustButton_ = new QPushButton;
    robustButton_->setObjectName("robustCompute");
    rform->addRow(robustButton_);
    for (const char* key : kRobustKeys) addRow(rform, key);
    robustStatus_ = new QLabel;
    robustStatus_->setObjectName("robustStatus");
    robustStatus_->setWordWrap(true);
    rform->addRow(robustStatus_);
    connect(robustButton_, &QPushButton::clicked, this, &QualityPanel::computeRobust);
    layout->addLayout(rform);
    layout->addStretch(1);
    retranslate();
}

QualityPanel::~QualityPanel() = default;

QLabel* QualityPanel::addRow(QFormLayout* form, const char* key) {
    const QString k = QString::fromLatin1(key);
    auto* value = new QLabel;
    value->setObjectName(QStringLiteral("quality_") + k);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* caption = new QLabel;
    form->addRow(caption, value);
    values_[k] = value;
    captions_[k] = caption;
    return value;
}

void QualityPanel::setRow(const char* key, const QString& text) {
    values_.at(QString::fromLatin1(key))->setText(text);
}

QString QualityPanel::valueText(const QString& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? QString() : it->second->text();
}

QString QualityPanel::statusText() const { return status_->text(); }

bool QualityPanel::computing() const { return worker_.busy() || robustWorker_.busy(); }

void QualityPanel::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(e);
}

void QualityPanel::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    refresh();  // hidden, it did not follow the contacts
}

void QualityPanel::retranslate() {
    captions_["force_closure"]->setText(tr("Force closure"));
    for (quality::Measure m : kAllMeasures) {
        QLabel* c = captions_[QString::fromLatin1(quality::measureName(m))];
        c->setText(measureTitle(m));
        c->setToolTip(measureHint(m));
    }
    //: the length torques are divided by in the wrench-space measures
    captions_["characteristic_length"]->setText(tr("Characteristic length"));
    captions_["characteristic_length"]->setToolTip(
        tr("Torques are divided by this length: the largest distance from the centre of mass "
           "to the mesh's vertices."));
    captions_["mu"]->setText(tr("Friction \u03bc\u2080"));
    for (int i = 0; i < 3; ++i) {
        QLabel* c = captions_[QString::fromLatin1(kTangentKeys[i])];
        //: %1 the finger (1..3): the unit tangent of its friction cone's first edge
        c->setText(tr("Finger %1, first cone edge").arg(i + 1));
        c->setStyleSheet(QStringLiteral("color: %1").arg(fingerColor(i + 1).name()));
    }
    captions_["edges"]->setText(tr("Cone edges"));
    robustTitle_->setText(tr("Robust measures"));
    for (int i = 0; i < robustMeasure_->count(); ++i)
        robustMeasure_->setItemText(
            i, measureTitle(quality::Measure(robustMeasure_->itemData(i).toInt())));
    robustCaptions_[0]->setText(tr("Measure"));
    robustCaptions_[1]->setText(tr("Samples N"));
    //: the friction coefficient is drawn from mu0 - dmu to mu0 + dmu (the robust measures)
    robustCaptions_[2]->setText(tr("Friction \u00b1\u0394\u03bc"));
    //: contacts are moved up to delta along the surface, millimetres
    robustCaptions_[3]->setText(tr("Position \u00b1\u03b4 (mm)"));
    robustCaptions_[4]->setText(tr("Seed"));
    robustButton_->setText(tr("Compute Robust Measures"));
    captions_["force_closure_probability"]->setText(tr("P(force closure)"));
    captions_["mean"]->setText(tr("Mean"));
    captions_["quantile_05"]->setText(tr("5 % quantile"));
    if (reading_.ok || !reading_.error.isEmpty()) show(reading_, shown_);
}

void QualityPanel::setDocument(GraspDocument* doc) {
    doc_ = doc;
    for (auto signal : {&GraspDocument::solutionChanged, &GraspDocument::graspRebuilt,
                        &GraspDocument::sceneReplaced, &GraspDocument::contactsCleared})
        connect(doc_, signal, this, &QualityPanel::refresh);
    refresh();
}

void QualityPanel::refresh() {
    if (!doc_ || !isVisible()) return;
    const std::shared_ptr<const quality::SceneObject> object = inputs_.object(*doc_);
    const int generation = ++posted_;
    if (!object) {
        QualityReading none;
        none.error = doc_->placedContacts() < 3 ? tr("Place three contacts to measure the grasp.")
                                                : tr("No object is open.");
        show(none, generation);
        return;
    }
    const int edges = edges_->value();
    // The evaluator lives on the worker thread; the reading comes back queued.
    worker_.post([this, object, edges, generation] {
        thread_local quality::WrenchSpace space;
        QualityReading r = measureSceneGrasp(*object, edges, space);
        QMetaObject::invokeMethod(
            this, [this, r = std::move(r), generation] { show(r, generation); },
            Qt::QueuedConnection);
    });
}

void QualityPanel::show(const QualityReading& r, int generation) {
    if (generation < shown_) return;  // an older reading than the one shown
    shown_ = generation;
    reading_ = r;
    const QString dash = QStringLiteral("\u2014");
    if (!r.ok) {
        for (auto& [key, label] : values_)
            if (key != "force_closure_probability" && key != "mean" && key != "quantile_05")
                label->setText(dash);
        status_->setText(r.error);
        emit readingShown();
        return;
    }
    const auto& q = r.wrench;
    const auto& h = r.holding;
    setRow("force_closure", q.forceClosure ? tr("yes") : tr("no"));
    for (quality::Measure m : kAllMeasures)
        setRow(quality::measureName(m),
               formatMeasure(quality::isHoldingMeasure(m)
                                 ? quality::holdingValue(h, m)
                                 : std::optional(quality::wrenchValue(q, m))));
    //: a length in millimetres
    setRow("characteristic_length",
           tr("%1 mm").arg(QLocale().toString(r.grasp.characteristicLength * 1000.0, 'f', 2)));
    setRow("mu", QLocale().toString(r.grasp.mu, 'g', 4));
    for (int i = 0; i < 3; ++i) setRow(kTangentKeys[i], formatVector(q.firstEdgeTangent[i], 3));
    status_->setText(!h.feasible ? tr("The paper's measure: the object cannot be held at rest "
                                      "with these contacts.")
                                 : QString());
    emit readingShown();
}

void QualityPanel::computeRobust() {
    if (!doc_) return;
    const std::shared_ptr<const quality::SceneObject> object = inputs_.object(*doc_);
    if (!object) {
        robustStatus_->setText(tr("Place three contacts to measure the grasp."));
        emit robustShown();
        return;
    }
    quality::RobustOptions o;
    o.samples = robustSamples_->value();
    o.dmu = robustDmu_->value();
    o.dpos = robustDposMm_->value() / 1000.0;
    o.seed = std::uint64_t(robustSeed_->value());
    const auto measure = quality::Measure(robustMeasure_->currentData().toInt());
    const int edges = edges_->value();
    auto tree = inputs_.tree(*doc_);
    robustRunning_ = true;
    robustButton_->setEnabled(false);
    robustStatus_->setText(tr("Computing\u2026"));
    robustWorker_.post([this, object, tree, measure, o, edges] {
        std::optional<quality::RobustResult> result;
        QString error;
        try {
            result = quality::sceneRobustQuality(*object, tree, object->scene.contacts, measure, o,
                                                 edges);
        } catch (const std::exception& e) {
            error = errorText(e);
        }
        QMetaObject::invokeMethod(
            this,
            [this, result, error] {
                robustRunning_ = false;
                robustButton_->setEnabled(true);
                const QString dash = QStringLiteral("\u2014");
                setRow("force_closure_probability",
                       result ? formatMeasure(result->forceClosureProbability) : dash);
                const bool any = result && result->defined > 0;
                setRow("mean", any ? formatMeasure(result->mean) : dash);
                setRow("quantile_05", any ? formatMeasure(result->quantile05) : dash);
                robustStatus_->setText(result ? tr("%1 of %2 samples define the measure.")
                                                    .arg(result->defined)
                                                    .arg(result->samples)
                                              : error);
                emit robustShown();
            },
            Qt::QueuedConnection);
    });
}

}  // namespace trigrasp::widgets
