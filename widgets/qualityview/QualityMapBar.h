// The quality map's colour bar over the view's top right corner: the
// measure and the finger the map is for (in its colour), the scale from the
// lowest to the highest value of the map shown, and whether a newer map is
// being computed. It lets the mouse through to the view.
#pragma once

#include <QWidget>

namespace trigrasp::widgets {

class QualityMapController;

class QualityMapBar : public QWidget {
    Q_OBJECT
public:
    QualityMapBar(QualityMapController* map, QWidget* view);

    QString titleText() const;  ///< "ε (L∞), finger 1"
    QString lowText() const;    ///< the scale's ends as written
    QString highText() const;

public slots:
    void update();

protected:
    void paintEvent(QPaintEvent* e) override;
    bool eventFilter(QObject* watched, QEvent* e) override;
    void changeEvent(QEvent* e) override;

private:
    void place();
    QualityMapController* map_;
};

}  // namespace trigrasp::widgets
