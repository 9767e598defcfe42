// W (eq 1), N (eq 5), lambda and R for the current fingertips, live and in
// monospace, so a student can check them against ALGORITHM.md by hand.
#pragma once

#include "grasp/GraspTypes.h"

#include <Eigen/Core>
#include <QWidget>

class QPlainTextEdit;

namespace trigrasp::widgets {

class GraspDocument;

/// W = [I I I; [r1]x [r2]x [r3]x], 6x9 (eq 1).
Eigen::Matrix<double, 6, 9> graspMatrix(const grasp::Triple& tips);
/// Columns N1, N2, N3: equal and opposite pairs along the contact lines (eq 5).
Eigen::Matrix<double, 9, 3> internalBasis(const grasp::Triple& tips);

class MatricesView : public QWidget {
    Q_OBJECT
public:
    explicit MatricesView(QWidget* parent = nullptr);
    QString text() const;

public slots:
    void showDocument(const trigrasp::widgets::GraspDocument* document);

private:
    QPlainTextEdit* text_;
};

}  // namespace trigrasp::widgets
