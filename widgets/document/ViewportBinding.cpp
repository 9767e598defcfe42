#include "document/ViewportBinding.h"

#include "document/EditSink.h"
#include "document/GraspDocument.h"
#include "viewport/Viewport.h"

namespace trigrasp::widgets {
namespace {
Eigen::Vector3d toEigen(const QVector3D& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

void DirectEdits::translate(const Eigen::Vector3d& d) { document_.translate(d); }
void DirectEdits::rotate(const Eigen::Vector3d& axis, double angle) {
    document_.rotateAboutCentre(axis, angle);
}
void DirectEdits::translateHand(const Eigen::Vector3d& d) { document_.translateHand(d); }
void DirectEdits::rotateHand(const Eigen::Vector3d& axis, double angle) {
    document_.rotateHand(axis, angle);
}
void DirectEdits::placeContact(int finger, const grasp::Contact& c) {
    document_.setContact(finger, c);
}

ViewportBinding::ViewportBinding(Viewport* viewport, GraspDocument* document, EditSink* edits,
                                 QObject* parent)
    : QObject(parent), viewport_(viewport), document_(document), edits_(edits) {
    viewport_->setViewState(&document_->viewState());
    connect(document_, &GraspDocument::viewChanged, viewport_, &Viewport::stateChanged);
    connect(document_, &GraspDocument::sceneReplaced, this,
            [this] { nextContact_ = document_->placedContacts() % 3; });
    connect(document_, &GraspDocument::contactsCleared, this, [this] { nextContact_ = 0; });
    connect(viewport_, &Viewport::resized, document_, &GraspDocument::setViewSize);
    connect(viewport_, &Viewport::objectTranslated, this,
            [this](QVector3D d) { edits_->translate(toEigen(d)); });
    connect(viewport_, &Viewport::objectRotated, this,
            [this](QVector3D axis, float angle) { edits_->rotate(toEigen(axis), angle); });
    connect(viewport_, &Viewport::handTranslated, this,
            [this](QVector3D d) { edits_->translateHand(toEigen(d)); });
    connect(viewport_, &Viewport::handRotated, this,
            [this](QVector3D axis, float angle) { edits_->rotateHand(toEigen(axis), angle); });
    connect(viewport_, &Viewport::surfaceClicked, this, [this](QVector3D o, QVector3D d) {
        // Until the grasp has its three contacts a click places the first
        // missing one (after Clear Contacts: 1, 2, 3); then clicks replace
        // them in turn.
        const int placed = document_->placedContacts();
        const int finger = placed < 3 ? placed : nextContact_;
        if (pick(finger, o, d)) nextContact_ = (finger + 1) % 3;
    });
    connect(viewport_, &Viewport::contactDragged, this,
            [this](int finger, QVector3D o, QVector3D d) { pick(finger, o, d); });
    connect(viewport_, &Viewport::dragFinished, this, [this] {
        edits_->dragFinished();
        emit editFinished();
    });
}

bool ViewportBinding::pick(int finger, const QVector3D& origin, const QVector3D& direction) {
    // The document's picker (Bullet ray test at the current pose); the edit goes to the sink.
    const auto contact = document_->pickSurface(toEigen(origin), toEigen(direction));
    if (!contact) {
        emit pickMissed();
        return false;
    }
    edits_->placeContact(finger, *contact);
    return true;
}

}  // namespace trigrasp::widgets
