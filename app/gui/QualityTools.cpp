#include "QualityTools.h"

#include <QActionGroup>
#include <QEvent>
#include <QMenu>
#include <QMenuBar>

#include "MainWindow.h"
#include "document/GraspDocument.h"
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
    window->installEventFilter(this);
    retranslate();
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
    for (QAction* a : measureMenu_->actions()) {
        const auto m = quality::Measure(a->data().toInt());
        // epsilon L1 takes a hull per sample: say that its map is slow.
        a->setText(m == quality::Measure::EpsilonL1 ? tr("%1 (slow)").arg(widgets::measureTitle(m))
                                                    : widgets::measureTitle(m));
    }
    bar_->update();
}

}  // namespace trigrasp::app
