// One identity per finger, wherever the user reads it: finger 1, 2, 3 (the
// word "finger", numbered from 1) and one colour each, used by the view's
// labels and cone rims, the Results table's columns, the plots' series and
// the Hand panel's rows. The colours are apart from the force arrows' blue,
// orange and magenta, the basis' teal and the margins' green, amber and red.
#pragma once

#include <QColor>
#include <QImage>

namespace trigrasp::widgets {

/// The colour of finger FINGER (1..3); grey outside that range.
QColor fingerColor(int finger);

/// The view's label of finger FINGER: its number in white on a disc of its
/// colour, PIXELS across (straight alpha, Format_RGBA8888).
QImage fingerLabelImage(int finger, int pixels);

}  // namespace trigrasp::widgets
