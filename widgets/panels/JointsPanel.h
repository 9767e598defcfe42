// The scene's hand, joint by joint, live during a drag: each moving joint's
// finger, its value with its limits as a bar, the torque tau = J^T ff its
// motor needs for the final forces and its ratio to the torque limit as a
// bar. Joints over their limit and fingers out of reach are highlighted; a
// line above the table says how far each unreachable finger is short.
#pragma once

#include <QWidget>

class QLabel;
class QTableWidget;

namespace trigrasp::widgets {

class GraspDocument;
class HandTrack;

class JointsPanel : public QWidget {
    Q_OBJECT
public:
    enum Column { Name, Finger, Value, Range, Torque, Limit, Load, ColumnCount };
    explicit JointsPanel(QWidget* parent = nullptr);

    QTableWidget* table() const { return table_; }
    /// The line above the table: the hand's name, or why there is none, and
    /// the fingers out of reach.
    QString statusText() const;

public slots:
    /// Shows DOCUMENT's hand in its current frame (rows made anew when the
    /// hand is another one).
    void showDocument(const trigrasp::widgets::GraspDocument* document);

protected:
    void changeEvent(QEvent* e) override;

private:
    void rebuild(const HandTrack* hand);
    void retranslate();

    QLabel* status_;
    QTableWidget* table_;
    const HandTrack* shown_ = nullptr;  ///< the hand the rows are for
    const GraspDocument* document_ = nullptr;
};

}  // namespace trigrasp::widgets
