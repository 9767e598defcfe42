// A mouse event sent straight to a widget, as the interaction suites press,
// drag and release with it (the left button unless it is a move).
#pragma once

#include <QApplication>
#include <QMouseEvent>
#include <QWidget>

namespace trigrasp::test {

inline void sendMouse(QWidget* w, QEvent::Type type, const QPointF& pos, Qt::MouseButtons buttons,
                      Qt::KeyboardModifiers mods = Qt::NoModifier) {
    const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent e(type, pos, w->mapToGlobal(pos), button, buttons, mods);
    QApplication::sendEvent(w, &e);
}

}  // namespace trigrasp::test
