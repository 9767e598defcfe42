// W (eq 1), N (eq 5), lambda and R for the current fingertips, live and in
// monospace, so a student can check them against docs/algorithm.md by hand. The
// matrices are the grasp model's own (grasp/GraspModel.h).
#pragma once

#include <QWidget>

#include "grasp/GraspTypes.h"

class QPlainTextEdit;

namespace trigrasp::widgets {

class GraspDocument;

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
