#include "QualityTools.h"

#include <QActionGroup>
#include <QEvent>
#include <QMenu>
#include <QMenuBar>

#include "EditController.h"
#include "MainWindow.h"
#include "document/GraspDocument.h"
#include "qualityview/FindGraspsDialog.h"
#include "qualityview/MeasureText.h"
#include "qualityview/QualityMapBar.h"
#include "qualityview/QualityMapController.h"
#include "viewport/Viewport.h"

namespace trigrasp::app {

QualityTools::QualityTools(MainWindow* window)
    : QObject(window),
      window_(window),
      map_(new widgets::QualityMapController(window->document(), this)),
      bar_(new widgets::QualityMapBar(map_, window->viewport())) {
    // The map is of the contact being dragged (finger 1 until one is).
    connect(window->viewport(), &widgets::Viewport::contactDragged, map_,
            [this](int finger) { map_->setFinger(finger); });
    auto* view = window->menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"));
    // Before the docks' entries, after the view's own.
    QAction* before = nullptr;
    for (QAction* a : view->actions())
        if (a->isSeparator()) before = a;
    mapAction_ = new QAction(this);
    mapAction_->setObjectName(QStringLiteral("qualityMapAction"));
    mapAction_->setCheckable(true);
    connect(mapAction_, &QAction::toggled, map_, &widgets::QualityMapController::setEnabled);
    view->insertAction(before, mapAction_);
    measureMenu_ = new QMenu(view);
    measureMenu_->setObjectName(QStringLiteral("qualityMapMeasureMenu"));
    auto* group = new QActionGroup(measureMenu_);
    for (quality::Measure m : widgets::kMapMeasures) {
        QAction* a = measureMenu_->addAction(QString());
        a->setCheckable(true);
        a->setChecked(m == map_->measure());
        a->setData(int(m));
        group->addAction(a);
        connect(a, &QAction::triggered, map_, [this, m] { map_->setMeasure(m); });
    }
    view->insertMenu(before, measureMenu_);
    // Edit > Find Grasps, after the automatic placement.
    auto* edit = window->menuBar()->findChild<QMenu*>(QStringLiteral("editMenu"));
    findAction_ = new QAction(this);
    findAction_->setObjectName(QStringLiteral("findGraspsAction"));
    connect(findAction_, &QAction::triggered, this, &QualityTools::showFindGrasps);
    edit->addAction(findAction_);
    window->installEventFilter(this);
    retranslate();
}

widgets::FindGraspsDialog* QualityTools::findGraspsDialog() {
    if (!find_) {
        find_ = new widgets::FindGraspsDialog(window_->document(), window_);
        // A grasp chosen in the list is one edit: its three contacts at once.
        connect(find_, &widgets::FindGraspsDialog::applyRequested, this,
                [this](const std::array<grasp::Contact, 3>& contacts) {
                    widgets::GraspDocument* doc = window_->document();
                    window_->edits()->record([] { return tr("Apply found grasp"); },
                                             [&] {
                                                 const widgets::GraspDocument::Batch once(*doc);
                                                 for (int i = 0; i < 3; ++i)
                                                     doc->setContact(i, contacts[i]);
                                             });
                });
    }
    return find_;
}

void QualityTools::showFindGrasps() {
    widgets::FindGraspsDialog* d = findGraspsDialog();
    d->show();
    d->raise();
    d->activateWindow();
}

bool QualityTools::eventFilter(QObject* watched, QEvent* e) {
    if (watched == window_ && e->type() == QEvent::LanguageChange) retranslate();
    return QObject::eventFilter(watched, e);
}

void QualityTools::retranslate() {
    mapAction_->setText(tr("Quality &Map"));
    mapAction_->setStatusTip(
        tr("Colour the surface by the measure the dragged contact would give there"));
    measureMenu_->setTitle(tr("Quality Map Mea&sure"));
    findAction_->setText(tr("&Find Grasps\u2026"));
    findAction_->setStatusTip(
        tr("Search the surface for the best grasps by a quality measure and apply one"));
    for (QAction* a : measureMenu_->actions()) {
        const auto m = quality::Measure(a->data().toInt());
        // epsilon L1 takes a hull per sample: say that its map is slow.
        a->setText(m == quality::Measure::EpsilonL1 ? tr("%1 (slow)").arg(widgets::measureTitle(m))
                                                    : widgets::measureTitle(m));
    }
    bar_->update();
}

}  // namespace trigrasp::app
