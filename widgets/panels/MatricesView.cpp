#include "panels/MatricesView.h"

#include <QFontDatabase>
#include <QPlainTextEdit>
#include <QVBoxLayout>

#include "document/GraspDocument.h"
#include "grasp/GraspModel.h"
#include "panels/Format.h"

namespace trigrasp::widgets {

MatricesView::MatricesView(QWidget* parent) : QWidget(parent), text_(new QPlainTextEdit(this)) {
    text_->setObjectName("matricesText");
    text_->setReadOnly(true);
    text_->setLineWrapMode(QPlainTextEdit::NoWrap);
    text_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(text_);
}

QString MatricesView::text() const { return text_->toPlainText(); }

void MatricesView::showDocument(const GraspDocument* doc) {
    if (!doc || doc->placedContacts() < 3) {
        text_->setPlainText(tr("Place three contacts to see the matrices."));
        return;
    }
    const grasp::Triple tips = doc->tipsNow();
    QString out;
    //: W: the grasp matrix of eq 1, fingertip positions in metres
    out += tr("W, grasp matrix (eq 1), 6×9:") + '\n' + formatMatrix(grasp::graspMatrix(tips), 4) +
           '\n';
    //: N: the internal-force basis of eq 5
    out += tr("N = [N1 N2 N3], internal-force basis (eq 5), 9×3 (m):") + '\n' +
           formatMatrix(grasp::nullBasis(tips), 4) + '\n';
    if (doc->hasSolution()) {
        out +=
            tr("\u03bb, internal-force coefficients (eq 6, |N\u03bb| = 1 at the initial grasp):") +
            '\n' + formatMatrix(doc->tracker()->initial().lambda.transpose(), 4) + '\n';
        out += tr("R, rotation since the initial grasp (Appendix B):") + '\n' +
               formatMatrix(doc->solution().displacement.rotation, 5);
    } else {
        out += doc->graspError();
    }
    text_->setPlainText(out);
}

}  // namespace trigrasp::widgets
