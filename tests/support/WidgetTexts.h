// The visible texts of a widget tree, one line per text, for the window
// baselines' NAME.texts.txt (Baselines.h): "path<TAB>text", the path made of
// each widget's class and objectName (or its index among siblings of the same
// class), the text with backslash, tab and newline escaped. Covered: labels,
// buttons (push, tool, check, radio), group box titles, dock titles, tab bars,
// line edits, combo boxes, spin boxes, text edits (plain text), item views
// (every cell and the visible headers), the status bar's message, and the menu
// bar with every menu and action (separators skipped). Widgets not on screen
// are skipped (hidden, behind another dock's tab, scrolled out of view); the
// menus are listed although closed. Plots drawn by Qt Charts are not
// widgets and are not covered.
#pragma once

#include <QStringList>

class QWidget;

namespace trigrasp::test {

QStringList widgetTexts(const QWidget* root);

/// TEXT with '\\', '\t' and '\n' written as "\\\\", "\\t" and "\\n".
QString escapedText(const QString& text);

}  // namespace trigrasp::test
