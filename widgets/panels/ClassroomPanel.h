// Classroom mode: the pipeline for the current state, one stage at a time
// (paper's equation numbers, formula, inputs, numbers), the matching objects
// highlighted in the viewport, and a projector mode with large, high-contrast
// type.
#pragma once

#include <QWidget>

#include "panels/PipelineSteps.h"

class QCheckBox;
class QListWidget;
class QSplitter;
class QPushButton;
class QTabWidget;
class QTextBrowser;

namespace trigrasp::widgets {

class GraspDocument;

class ClassroomPanel : public QWidget {
    Q_OBJECT
public:
    explicit ClassroomPanel(QWidget* parent = nullptr);

    int stepCount() const { return int(steps_.size()); }
    int currentStep() const { return current_; }
    const std::vector<PipelineStep>& steps() const { return steps_; }
    QString detailText() const;  ///< plain text of the shown step
    bool projectorMode() const;
    /// Extra pages (comparisons, operation counts) added by the application.
    void addPage(QWidget* page, const QString& title);

    /// Style sheet for projector mode: large type, high contrast.
    static QString projectorStyleSheet();

public slots:
    void showDocument(const trigrasp::widgets::GraspDocument* document);
    void setCurrentStep(int index);
    void next();
    void previous();
    void setProjectorMode(bool on);

signals:
    void highlightRequested(const trigrasp::widgets::ViewOptions& options);
    void projectorModeChanged(bool on);

protected:
    void changeEvent(QEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

private:
    void fitSplit();
    void retranslate();
    void showCurrent();

    std::vector<PipelineStep> steps_;
    int current_ = 0;
    QTabWidget* tabs_;
    QSplitter* split_ = nullptr;
    QList<int> splitBeforeProjector_;  ///< the list and text widths when projector mode began
    bool splitPending_ = true;  ///< the list and text widths are set once the panel is shown, and
                                ///< on a projector toggle
    QListWidget* list_;
    QTextBrowser* detail_;
    QPushButton* prev_;
    QPushButton* next_;
    QCheckBox* projector_;
};

}  // namespace trigrasp::widgets
