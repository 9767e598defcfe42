// A window given its size and shown, as the window suites start one: false
// when it never got on the screen.
#pragma once

#include <QSize>
#include <QTest>
#include <QWidget>

namespace trigrasp::test {

inline bool showAt(QWidget& w, QSize size) {
    w.resize(size);
    w.show();
    return QTest::qWaitForWindowExposed(&w);
}

}  // namespace trigrasp::test
