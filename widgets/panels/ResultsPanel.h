// What the latest ForceSolution holds, per finger and for the grasp:
// forces (vectors and magnitudes), cone margins, a_j, the critical finger,
// k, feasibility and its reason, the displacement and the rigidity residual.
#pragma once

#include <QWidget>

#include "grasp/GraspTypes.h"
#include "scene/Scene.h"

class QFormLayout;
class QLabel;
class QTableWidget;

namespace trigrasp::widgets {

class GraspDocument;

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    /// Rows of the per-finger table; the columns are fingers 1, 2, 3.
    enum Row {
        Manipulation,
        ManipulationNorm,
        Internal,
        InternalNorm,
        Final,
        FinalNorm,
        MarginNewton,
        MarginDegree,
        LowerBound,
        Critical,
        RowCount
    };
    explicit ResultsPanel(QWidget* parent = nullptr);
    /// Wide enough for every finger column's numbers; the window may give less.
    QSize sizeHint() const override;

    QTableWidget* table() const { return table_; }
    QString summaryText(const QString& key)
        const;  ///< "k", "feasible", "case", "angle", "axis", "pitch", "residual"

    /// Translated name of a displacement case.
    static QString caseName(grasp::DisplacementCase c);

public slots:
    void showDocument(const trigrasp::widgets::GraspDocument* document);

protected:
    void changeEvent(QEvent* e) override;
    bool eventFilter(QObject* watched, QEvent* e) override;

private:
    int preferredWidth_ = 0;
    int fingerColumn_ = 0;  ///< least width of a finger column (numbers and header)
    void fitCaptions();
    void fitSummary();
    void retranslate();
    void sizeVectorRows();
    void clear(const QString& reason);
    QLabel* summary(QFormLayout* form, const QString& key);
    void setCaption(const QString& key, const QString& text);

    QTableWidget* table_;
    QWidget* summaryBox_;
    std::vector<std::pair<QString, QLabel*>> summary_;
    std::vector<std::pair<QString, QLabel*>> captions_;
};

}  // namespace trigrasp::widgets
