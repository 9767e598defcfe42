// Wires a Viewport to a GraspDocument: the view draws the document's
// ViewState; drags and clicks in the view become document edits. The main
// window and the interaction tests use the same wiring.
#pragma once

#include <QObject>
#include <functional>

namespace trigrasp::widgets {

class GraspDocument;
class Viewport;

class ViewportBinding : public QObject {
    Q_OBJECT
public:
    ViewportBinding(Viewport* viewport, GraspDocument* document, QObject* parent = nullptr);

    /// The finger the next click on the surface places (0..2).
    int nextContact() const { return nextContact_; }
    void setNextContact(int finger) { nextContact_ = finger % 3; }

signals:
    /// A click or drag on the surface missed the object.
    void pickMissed();
    /// A drag (object or contact) ended; for undo merging.
    void editFinished();

private:
    Viewport* viewport_;
    GraspDocument* document_;
    int nextContact_ = 0;
};

}  // namespace trigrasp::widgets
