// What the panel suites share: the default scene moved away from its initial
// grasp (so displacement and k are not trivial), the panels' own number
// formatting, a text committed into a parameter field, and the suite's
// set-up (German decimals, a new moved document before each test).
#pragma once

#include <QLineEdit>
#include <QLocale>
#include <QObject>
#include <QtTest>
#include <memory>

#include "document/GraspDocument.h"
#include "panels/Format.h"
#include "panels/NumberField.h"
#include "panels/ParametersPanel.h"

namespace trigrasp::test {

/// The default scene, translated and turned; the suite stops when it cannot be read.
inline std::unique_ptr<widgets::GraspDocument> movedDefault() {
    auto doc = std::make_unique<widgets::GraspDocument>();
    QString error;
    if (!doc->loadScene(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json", &error))
        qFatal("%s", qPrintable(error));
    doc->translate({0.01, -0.02, 0.03});
    doc->rotateAboutCentre({0.3, 1.0, 0.2}, 0.6);
    return doc;
}

/// The panels' formatting (tested on its own in numbersThatRoundToZeroHaveNoSign).
inline QString num(double v, int d = 3) { return widgets::formatNumber(v, d); }

/// TEXT typed into the field KEY of P and the edit finished.
inline void commit(widgets::ParametersPanel& p, const QString& key, const QString& text) {
    QLineEdit* e = p.field(key)->editor();
    e->setText(text);
    emit e->editingFinished();
}

/// The base of a panel suite: German number formatting for the whole suite,
/// and before each test doc_, the moved default scene with its solution.
class PanelSuite : public QObject {
    Q_OBJECT

protected:
    std::unique_ptr<widgets::GraspDocument> doc_;

private slots:
    void initTestCase() { QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany)); }
    void init() {
        doc_ = movedDefault();
        QVERIFY(doc_->hasSolution());
    }
};

}  // namespace trigrasp::test
