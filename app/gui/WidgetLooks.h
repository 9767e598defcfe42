// The fonts and header sizes of every widget in a window, taken before a
// style sheet changes them and given back after it is removed: widgets that
// were hidden meanwhile (the docks projector mode puts aside) and header
// views, which keep the section sizes the large font gave them, kept giant,
// clipped text until a restart.
#pragma once

#include <QFont>
#include <QHeaderView>
#include <QPointer>
#include <QWidget>
#include <vector>

namespace trigrasp::app {

class WidgetLooks {
public:
    /// Remembers every descendant of WINDOW (replacing what was remembered).
    void take(QWidget* window);
    /// Gives every remembered widget that still exists its font back, and
    /// header views their default and section sizes; then forgets them.
    void restore();
    bool empty() const { return widgets_.empty(); }

private:
    struct Look {
        QPointer<QWidget> widget;
        QFont font;
        bool ownFont = false;  ///< the font was set on the widget, not inherited
    };
    struct Header {
        QPointer<QHeaderView> header;
        int defaultSection = 0;
        std::vector<int> sections;
    };
    std::vector<Look> widgets_;
    std::vector<Header> headers_;
};

}  // namespace trigrasp::app
