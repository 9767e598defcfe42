#include "qualityview/FindGraspsDialog.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "document/CoreText.h"
#include "document/GraspDocument.h"
#include "quality/HoldingMeasure.h"
#include "qualityview/MeasureText.h"

namespace trigrasp::widgets {

namespace {
// The table's columns after the ranking measure's: every wrench-space measure.
constexpr std::array<quality::Measure, 5> kColumns{
    quality::Measure::EpsilonL1, quality::Measure::EpsilonLinf, quality::Measure::GwsVolume,
    quality::Measure::SigmaMin, quality::Measure::Isotropy};
}  // namespace

FindGraspsDialog::FindGraspsDialog(GraspDocument* doc, QWidget* parent)
    : QDialog(parent),
      doc_(doc),
      samples_(new QSpinBox),
      top_(new QSpinBox),
      measure_(new QComboBox),
      seed_(new QSpinBox),
      search_(new QPushButton),
      cancel_(new QPushButton),
      progress_(new QProgressBar),
      status_(new QLabel),
      table_(new QTableWidget(0, int(kColumns.size()) + 1)),
      poll_(new QTimer(this)) {
    setObjectName(QStringLiteral("findGraspsDialog"));
    samples_->setObjectName(QStringLiteral("findSamples"));
    samples_->setRange(3, 20000);
    samples_->setValue(300);
    top_->setObjectName(QStringLiteral("findTop"));
    top_->setRange(1, 100);
    top_->setValue(5);
    measure_->setObjectName(QStringLiteral("findMeasure"));
    for (quality::Measure m : kAllMeasures) measure_->addItem(QString(), int(m));
    seed_->setObjectName(QStringLiteral("findSeed"));
    seed_->setRange(0, 1 << 30);
    seed_->setValue(1);
    auto* form = new QFormLayout;
    QWidget* fields[] = {samples_, top_, measure_, seed_};
    for (int i = 0; i < 4; ++i) {
        captions_[i] = new QLabel;
        form->addRow(captions_[i], fields[i]);
    }
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(search_);
    buttons->addWidget(cancel_);
    buttons->addWidget(progress_, 1);
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    cancel_->setEnabled(false);
    status_->setObjectName(QStringLiteral("findStatus"));
    status_->setWordWrap(true);
    table_->setObjectName(QStringLiteral("findTable"));
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setMouseTracking(true);
    table_->viewport()->installEventFilter(this);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(status_);
    layout->addWidget(table_, 1);
    connect(search_, &QPushButton::clicked, this, &FindGraspsDialog::startSearch);
    connect(cancel_, &QPushButton::clicked, this, &FindGraspsDialog::cancelSearch);
    connect(table_, &QTableWidget::cellEntered, this, [this](int row, int) { preview(row); });
    connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
        if (row < 0 || row >= int(grasps_.size())) return;
        preview(-1);
        emit applyRequested(grasps_[std::size_t(row)].grasp.contacts);
    });
    // The bar follows the workers' progress, read where they leave it.
    poll_->setInterval(100);
    connect(poll_, &QTimer::timeout, this,
            [this] { progress_->setValue(int(fraction_.load() * 1000.0)); });
    retranslate();
    resize(640, 480);
}

FindGraspsDialog::~FindGraspsDialog() {
    stopWorker();
    preview(-1);
}

void FindGraspsDialog::stopWorker() {
    cancel_flag_.store(true);
    if (worker_.joinable()) worker_.join();
}

QString FindGraspsDialog::statusText() const { return status_->text(); }

void FindGraspsDialog::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    QDialog::changeEvent(e);
}

bool FindGraspsDialog::eventFilter(QObject* watched, QEvent* e) {
    if (watched == table_->viewport() && e->type() == QEvent::Leave) preview(-1);
    return QDialog::eventFilter(watched, e);
}

void FindGraspsDialog::done(int r) {
    cancelSearch();
    preview(-1);
    QDialog::done(r);
}

void FindGraspsDialog::retranslate() {
    setWindowTitle(tr("Find Grasps"));
    captions_[0]->setText(tr("Surface samples"));
    captions_[1]->setText(tr("Best K"));
    captions_[2]->setText(tr("Rank by"));
    captions_[3]->setText(tr("Seed"));
    for (int i = 0; i < measure_->count(); ++i)
        measure_->setItemText(i, measureTitle(quality::Measure(measure_->itemData(i).toInt())));
    search_->setText(tr("Search"));
    cancel_->setText(tr("Cancel"));
    listGrasps();
}

void FindGraspsDialog::startSearch() {
    if (running_) return;
    const std::shared_ptr<const quality::SceneObject> object = inputs_.object(*doc_, false);
    if (!object) {
        status_->setText(tr("No object is open."));
        return;
    }
    stopWorker();  // a finished search's thread
    cancel_flag_.store(false);
    fraction_.store(0.0);
    running_ = true;
    cancelled_ = false;
    search_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    status_->setText(tr("Searching\u2026"));
    grasps_.clear();
    preview(-1);
    listGrasps();
    poll_->start();
    const scene::MeshPtr mesh = doc_->mesh();
    const int count = samples_->value();
    const std::uint64_t seed = std::uint64_t(seed_->value());
    quality::SynthesisOptions o;
    o.top = top_->value();
    o.measure = quality::Measure(measure_->currentData().toInt());
    o.mu = object->scene.friction.mu0;
    o.characteristicLength = object->characteristicLength;
    o.centerOfMass = object->centerOfMass;
    listedMeasure_ = o.measure;
    o.cancel = &cancel_flag_;
    o.progress = [this](double f) {
        fraction_.store(f);
        return !cancel_flag_.load();
    };
    const quality::Measure measure = o.measure;
    o.holding = [object, measure](const quality::WrenchGrasp& g) {
        return quality::holdingValue(quality::sceneHolding(*object, g.contacts), measure);
    };
    worker_ = std::thread([this, mesh, count, seed, o = std::move(o)] {
        quality::SynthesisResult result;
        QString error;
        try {
            const auto points =
                quality::sampleSurface(mesh->vertices, mesh->triangles, count, seed);
            result = quality::synthesize(points, o);
        } catch (const std::exception& e) {
            error = errorText(e);
        }
        QMetaObject::invokeMethod(
            this,
            [this, result = std::move(result), error]() mutable {
                finish(std::move(result), error);
            },
            Qt::QueuedConnection);
    });
}

void FindGraspsDialog::cancelSearch() {
    if (running_) cancel_flag_.store(true);
}

void FindGraspsDialog::finish(quality::SynthesisResult result, QString error) {
    if (worker_.joinable()) worker_.join();  // it has posted this as its last act
    poll_->stop();
    running_ = false;
    search_->setEnabled(true);
    cancel_->setEnabled(false);
    cancelled_ = result.cancelled;
    if (!error.isEmpty()) {
        status_->setText(error);
    } else if (result.cancelled) {
        status_->setText(tr("Cancelled."));
    } else {
        progress_->setValue(1000);
        grasps_ = std::move(result.grasps);
        status_->setText(grasps_.empty()
                             ? tr("No force-closure grasp among these samples.")
                             : tr("%1 grasps found; point at one to see it, click to apply it.")
                                   .arg(grasps_.size()));
    }
    listGrasps();
    emit searchFinished();
}

void FindGraspsDialog::listGrasps() {
    QStringList headers{measureTitle(listedMeasure_)};
    for (quality::Measure m : kColumns) headers << measureTitle(m);
    table_->setHorizontalHeaderLabels(headers);
    table_->setRowCount(int(grasps_.size()));
    for (int r = 0; r < int(grasps_.size()); ++r) {
        const quality::SynthesisGrasp& g = grasps_[std::size_t(r)];
        table_->setItem(r, 0, new QTableWidgetItem(formatMeasure(g.score)));
        for (int c = 0; c < int(kColumns.size()); ++c)
            table_->setItem(r, c + 1,
                            new QTableWidgetItem(formatMeasure(
                                quality::wrenchValue(g.quality, kColumns[std::size_t(c)]))));
    }
}

void FindGraspsDialog::preview(int row) {
    GraspPreviewItem p;
    if (row >= 0 && row < int(grasps_.size())) {
        p.shown = true;
        const auto& c = grasps_[std::size_t(row)].grasp.contacts;
        for (int i = 0; i < 3; ++i) {
            p.position[i] = QVector3D(float(c[i].position.x()), float(c[i].position.y()),
                                      float(c[i].position.z()));
            p.normalInward[i] =
                QVector3D(float(c[i].normalInward.x()), float(c[i].normalInward.y()),
                          float(c[i].normalInward.z()));
        }
    }
    if (p.shown || doc_->viewState().preview.shown) doc_->setGraspPreview(p);
}

}  // namespace trigrasp::widgets
