#include "document/ViewportBinding.h"

#include "document/GraspDocument.h"
#include "viewport/Viewport.h"

namespace trigrasp::widgets {
namespace {
Eigen::Vector3d toEigen(const QVector3D& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

ViewportBinding::ViewportBinding(Viewport* viewport, GraspDocument* document, QObject* parent)
    : QObject(parent), viewport_(viewport), document_(document) {
    viewport_->setViewState(&document_->viewState());
    connect(document_, &GraspDocument::viewChanged, viewport_, &Viewport::stateChanged);
    connect(document_, &GraspDocument::sceneReplaced, this, [this] { nextContact_ = 0; });
    connect(document_, &GraspDocument::contactsCleared, this, [this] { nextContact_ = 0; });
    connect(viewport_, &Viewport::resized, document_, &GraspDocument::setViewSize);
    connect(viewport_, &Viewport::objectTranslated, document_,
            [this](QVector3D d) { document_->translate(toEigen(d)); });
    connect(viewport_, &Viewport::objectRotated, document_, [this](QVector3D axis, float angle) {
        document_->rotateAboutCentre(toEigen(axis), angle);
    });
    connect(viewport_, &Viewport::surfaceClicked, this, [this](QVector3D o, QVector3D d) {
        if (document_->placeContact(nextContact_, toEigen(o), toEigen(d))) nextContact_ = (nextContact_ + 1) % 3;
        else emit pickMissed();
    });
    connect(viewport_, &Viewport::contactDragged, this, [this](int finger, QVector3D o, QVector3D d) {
        if (!document_->placeContact(finger, toEigen(o), toEigen(d))) emit pickMissed();
    });
    connect(viewport_, &Viewport::dragFinished, this, &ViewportBinding::editFinished);
}

}  // namespace trigrasp::widgets
