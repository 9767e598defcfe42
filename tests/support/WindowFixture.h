// What the main-window suites share: the default scene in a new document,
// the suite's set-up (a display platform the window can show on, test-mode
// paths, settings of the suite's own organisation), a parameter edit typed
// into its field, and the main() that makes the GL format and the application.
#pragma once

#include <QApplication>
#include <QLineEdit>
#include <QLocale>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "MainWindow.h"
#include "document/GraspDocument.h"
#include "panels/NumberField.h"
#include "panels/ParametersPanel.h"
#include "viewport/OffscreenView.h"

namespace trigrasp::test {

inline const char* const kDefaultScene = TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json";

/// The default scene, loaded; the suite stops when it cannot be read.
inline std::unique_ptr<widgets::GraspDocument> loadDefault() {
    auto doc = std::make_unique<widgets::GraspDocument>();
    QString error;
    if (!doc->loadScene(kDefaultScene, &error)) qFatal("%s", qPrintable(error));
    return doc;
}

/// A path in this run's scratch folder, in the build directory (removed at exit).
inline QString scratch(const QString& name) {
    static QTemporaryDir dir(QStringLiteral(TRIGRASP_BINARY_DIR "/tests/window-XXXXXX"));
    if (!dir.isValid()) qFatal("cannot make a scratch folder in %s/tests", TRIGRASP_BINARY_DIR);
    return dir.filePath(name);
}

/// What an undo must give back exactly: k, the final forces, the pose, mu0
/// and the placed contacts.
struct Fingerprint {
    double k;
    grasp::Triple ff;
    Eigen::Matrix4d pose;
    double mu0;
    int placed;
    bool operator==(const Fingerprint& o) const {
        return k == o.k && ff == o.ff && pose == o.pose && mu0 == o.mu0 && placed == o.placed;
    }
};

inline Fingerprint print(const widgets::GraspDocument& d) {
    return {d.solution().k, d.solution().finalForce, d.worldFromObject().matrix(),
            d.scene().friction.mu0, d.placedContacts()};
}

/// Types MU into the window's mu0 field and finishes the edit.
inline void editMu(app::MainWindow& w, double mu) {
    QLineEdit* e = w.parameters()->field("mu0")->editor();
    e->setText(QLocale().toString(mu, 'f', 3));
    emit e->editingFinished();
}

}  // namespace trigrasp::test

/// The start of a window suite's initTestCase(). CTest runs these suites
/// under xvfb; the application refuses the offscreen and minimal platforms
/// for its window, and so does a suite.
#define TRIGRASP_WINDOW_SUITE(organisation)                                        \
    do {                                                                           \
        if (!trigrasp::app::MainWindow::platformCanShowWindow())                   \
            QSKIP("the main window needs a display platform: run under xvfb-run"); \
        QStandardPaths::setTestModeEnabled(true);                                  \
        QCoreApplication::setOrganizationName(organisation);                       \
    } while (false)

/// main() of a window suite: the GL format the window's view needs, then the tests.
#define TRIGRASP_WINDOW_MAIN(Suite)                                                  \
    int main(int argc, char** argv) {                                                \
        QSurfaceFormat::setDefaultFormat(trigrasp::widgets::defaultSurfaceFormat()); \
        QApplication app(argc, argv);                                                \
        Suite t;                                                                     \
        return QTest::qExec(&t, argc, argv);                                         \
    }

namespace trigrasp::test {

/// The base of a window suite of this folder's organisation: the suite's
/// set-up, and before each test doc, the default scene in a new document
/// (a test that needs it loaded later loads it again).
class WindowSuite : public QObject {
    Q_OBJECT

protected:
    std::unique_ptr<widgets::GraspDocument> doc;

private slots:
    void initTestCase() { TRIGRASP_WINDOW_SUITE("TriGraspTest"); }
    void init() { doc = loadDefault(); }
    void cleanup() { doc.reset(); }
};

}  // namespace trigrasp::test
