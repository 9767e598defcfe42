#include "WidgetTexts.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QTabBar>
#include <QTableView>
#include <QTextDocumentFragment>
#include <QTextEdit>
#include <QTreeView>
#include <utility>

namespace trigrasp::test {

QString escapedText(const QString& text) {
    QString out = text;
    out.replace(QLatin1Char('\\'), QLatin1String("\\\\"));
    out.replace(QLatin1Char('\t'), QLatin1String("\\t"));
    out.replace(QLatin1Char('\n'), QLatin1String("\\n"));
    return out;
}

namespace {

class Collector {
public:
    QStringList lines;

    void add(const QString& path, const QString& text) {
        if (!text.isEmpty()) lines << path + QLatin1Char('\t') + escapedText(text);
    }

    void widget(const QWidget* w, const QString& path) {
        own(w, path);
        // Item views list their cells, headers included; their viewport and
        // header widgets are not walked again.
        if (qobject_cast<const QAbstractItemView*>(w) || qobject_cast<const QMenuBar*>(w)) return;
        const QObjectList& kids = w->children();
        for (const QObject* o : kids) {
            if (!o->isWidgetType()) continue;
            const auto* child = static_cast<const QWidget*>(o);
            if (!shown(child)) continue;
            widget(child, path + QLatin1Char('/') + segment(child));
        }
    }

private:
    /// On screen: shown, and not clipped away (a dock behind another's tab,
    /// a group scrolled out of its scroll area).
    static bool shown(const QWidget* w) {
        if (!w->isVisible()) return false;
        const QWidget* window = w->window();
        QRect r(w->mapTo(window, QPoint(0, 0)), w->size());
        for (const QWidget* a = w->parentWidget(); a && !r.isEmpty(); a = a->parentWidget())
            r &= QRect(a == window ? QPoint(0, 0) : a->mapTo(window, QPoint(0, 0)), a->size());
        return !r.isEmpty();
    }

    /// "Class#objectName", or "Class[i]" when siblings of the same class have no name to tell them
    /// apart.
    static QString segment(const QWidget* w) {
        const QString cls = QString::fromLatin1(w->metaObject()->className());
        if (!w->objectName().isEmpty()) return cls + QLatin1Char('#') + w->objectName();
        int index = 0, count = 0;
        for (const QObject* o : w->parent()->children()) {
            if (!o->isWidgetType() || !shown(static_cast<const QWidget*>(o))) continue;
            if (o->metaObject() != w->metaObject() || !o->objectName().isEmpty()) continue;
            if (o == w) index = count;
            ++count;
        }
        return count > 1 ? QStringLiteral("%1[%2]").arg(cls).arg(index) : cls;
    }

    static QString labelText(const QLabel* l) {
        const bool rich = l->textFormat() == Qt::RichText ||
                          (l->textFormat() == Qt::AutoText && Qt::mightBeRichText(l->text()));
        return rich ? QTextDocumentFragment::fromHtml(l->text()).toPlainText() : l->text();
    }

    /// The property that holds the one text a widget of each class shows
    /// (its class's own, for a QLabel and a QStatusBar below).
    static constexpr std::pair<const char*, const char*> kTextProperty[] = {
        {"QAbstractButton", "text"}, {"QGroupBox", "title"},         {"QDockWidget", "windowTitle"},
        {"QLineEdit", "text"},       {"QComboBox", "currentText"},   {"QAbstractSpinBox", "text"},
        {"QTextEdit", "plainText"},  {"QPlainTextEdit", "plainText"}};

    void own(const QWidget* w, const QString& path) {
        if (const auto* l = qobject_cast<const QLabel*>(w)) return add(path, labelText(l));
        for (const auto& [cls, property] : kTextProperty)
            if (w->inherits(cls)) return add(path, w->property(property).toString());
        if (const auto* s = qobject_cast<const QStatusBar*>(w))
            add(path, s->currentMessage());
        else if (const auto* tb = qobject_cast<const QTabBar*>(w)) {
            for (int i = 0; i < tb->count(); ++i)
                add(QStringLiteral("%1/tab[%2]").arg(path).arg(i), tb->tabText(i));
        } else if (const auto* v = qobject_cast<const QAbstractItemView*>(w))
            itemView(v, path);
        else if (const auto* m = qobject_cast<const QMenuBar*>(w)) {
            const QList<QAction*> actions = m->actions();
            for (int i = 0; i < actions.size(); ++i)
                action(actions[i], QStringLiteral("%1/menu[%2]").arg(path).arg(i));
        }
    }

    void action(const QAction* a, const QString& path) {
        if (a->isSeparator() || !a->isVisible()) return;
        add(path, a->text());
        if (const QMenu* m = a->menu()) {
            const QList<QAction*> actions = m->actions();
            for (int i = 0; i < actions.size(); ++i)
                action(actions[i], QStringLiteral("%1/action[%2]").arg(path).arg(i));
        }
    }

    void itemView(const QAbstractItemView* v, const QString& path) {
        const QAbstractItemModel* model = v->model();
        if (!model || qobject_cast<const QHeaderView*>(v)) return;
        const auto* table = qobject_cast<const QTableView*>(v);
        const auto* tree = qobject_cast<const QTreeView*>(v);
        const QHeaderView* top = table  ? table->horizontalHeader()
                                 : tree ? tree->header()
                                        : nullptr;
        const QHeaderView* side = table ? table->verticalHeader() : nullptr;
        const QModelIndex root = v->rootIndex();
        const int rows = model->rowCount(root), columns = model->columnCount(root);
        if (top && top->isVisible())
            for (int c = 0; c < columns; ++c)
                add(QStringLiteral("%1/column-header[%2]").arg(path).arg(c),
                    model->headerData(c, Qt::Horizontal).toString());
        for (int r = 0; r < rows; ++r) {
            if (table && table->isRowHidden(r)) continue;
            if (side && side->isVisible())
                add(QStringLiteral("%1/row-header[%2]").arg(path).arg(r),
                    model->headerData(r, Qt::Vertical).toString());
            for (int c = 0; c < columns; ++c) {
                if (table && table->isColumnHidden(c)) continue;
                add(QStringLiteral("%1/cell[%2,%3]").arg(path).arg(r).arg(c),
                    model->data(model->index(r, c, root)).toString());
            }
        }
    }
};

}  // namespace

QStringList widgetTexts(const QWidget* root) {
    Collector c;
    const QString cls = QString::fromLatin1(root->metaObject()->className());
    c.widget(root,
             root->objectName().isEmpty() ? cls : cls + QLatin1Char('#') + root->objectName());
    return c.lines;
}

}  // namespace trigrasp::test
