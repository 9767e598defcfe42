#include "WidgetLooks.h"

namespace trigrasp::app {

void WidgetLooks::take(QWidget* window) {
    widgets_.clear();
    headers_.clear();
    for (QWidget* w : window->findChildren<QWidget*>()) {
        widgets_.push_back({w, w->font(), w->testAttribute(Qt::WA_SetFont)});
        if (auto* h = qobject_cast<QHeaderView*>(w)) {
            Header saved{h, h->defaultSectionSize(), {}};
            for (int i = 0; i < h->count(); ++i) saved.sections.push_back(h->sectionSize(i));
            headers_.push_back(std::move(saved));
        }
    }
}

void WidgetLooks::restore() {
    for (const Look& l : widgets_) {
        if (!l.widget || l.widget->font() == l.font) continue;
        l.widget->setFont(l.font);
        // An inherited font stays inherited: later changes to the parent's reach it.
        if (!l.ownFont) l.widget->setAttribute(Qt::WA_SetFont, false);
    }
    for (const Header& h : headers_) {
        if (!h.header) continue;
        if (h.header->defaultSectionSize() != h.defaultSection)
            h.header->setDefaultSectionSize(h.defaultSection);
        for (int i = 0; i < int(h.sections.size()) && i < h.header->count(); ++i)
            if (h.header->sectionSize(i) != h.sections[std::size_t(i)] &&
                h.header->sectionResizeMode(i) != QHeaderView::Stretch)
                h.header->resizeSection(i, h.sections[std::size_t(i)]);
    }
    widgets_.clear();
    headers_.clear();
}

}  // namespace trigrasp::app
