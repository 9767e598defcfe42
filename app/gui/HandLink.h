// Connects the hand panel to the open grasp: builds the teleoperation loop
// from the document's tracker spec whenever the grasp changes (and hands it
// to the panel's link thread, which alone uses it from then on), moves the
// object when the hand leads (follow hand), and sends the dragged pose when
// the user leads (drive).
#pragma once

#include <QObject>
#include <QPointer>

namespace trigrasp::widgets {
class GraspDocument;
class HandPanel;
}  // namespace trigrasp::widgets

namespace trigrasp::app {

class HandLink : public QObject {
    Q_OBJECT
public:
    HandLink(widgets::GraspDocument* document, widgets::HandPanel* panel,
             QObject* parent = nullptr);
    ~HandLink() override;

private:
    void rebuildLoop();
    void sendDrivenPose();

    widgets::GraspDocument* document_;
    QPointer<widgets::HandPanel> panel_;  ///< a dock child: may go before this object
    bool applyingHandPose_ = false;
};

}  // namespace trigrasp::app
