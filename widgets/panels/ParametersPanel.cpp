#include "panels/ParametersPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPointer>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>

#include "panels/Format.h"
#include "panels/NumberField.h"
#include "scene/Units.h"

namespace trigrasp::widgets {
namespace {

/// A number in the user's locale with all its digits ("0.04001", not "0.0400").
QString shortest(double v) { return QLocale().toString(v, 'g', QLocale::FloatingPointShortest); }

}  // namespace

// The column's least width is its form's, read when asked: the form's hint
// follows its fields' current fonts (a width set at a font change kept the
// projector's 480 px once the normal font was back).
class ParametersPanel::ColumnScroll : public QScrollArea {
public:
    using QScrollArea::QScrollArea;
    QSize minimumSizeHint() const override {
        const QSize base = QScrollArea::minimumSizeHint();
        if (!widget()) return base;
        return {widget()->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width() +
                    2 * frameWidth(),
                base.height()};
    }
    QSize sizeHint() const override {
        return QScrollArea::sizeHint().expandedTo(minimumSizeHint());
    }

protected:
    bool eventFilter(QObject* o, QEvent* e) override {
        if (o == widget() && e->type() == QEvent::LayoutRequest) updateGeometry();
        return QScrollArea::eventFilter(o, e);
    }
};

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
    auto* inner = new QWidget;
    auto* column = new QVBoxLayout(inner);
    column->addWidget(frictionGroup());
    column->addWidget(objectGroup());
    column->addWidget(wrenchGroup());
    column->addWidget(fingersGroup());
    column->addWidget(displayGroup());
    column->addStretch(1);
    scroll_ = new ColumnScroll(this);
    scroll_->setWidget(inner);
    scroll_->setWidgetResizable(true);
    // Scrolled up and down only: the column is as wide as its form needs
    // (ColumnScroll), so no field is ever half hidden behind a sideways scroll.
    scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll_);
    retranslate();
}

void ParametersPanel::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(e);
}

bool ParametersPanel::eventFilter(QObject* watched, QEvent* e) {
    // The wheel over the unit chooser scrolls the column unless the chooser
    // has the focus: scrolling past it must not rescale the object.
    if (watched == unit_ && e->type() == QEvent::Wheel && !unit_->hasFocus()) {
        e->ignore();  // on to the scroll area
        return true;
    }
    return QWidget::eventFilter(watched, e);
}

void ParametersPanel::retranslate() {
    friction_->setTitle(tr("Friction"));
    //: mu0: the assumed friction coefficient of the paper (dimensionless)
    setCaption("mu0", tr("\u03bc\u2080"));
    //: sf: the safety factor, strictly between 0 and 1
    setCaption("sf", tr("Safety factor sf"));

    object_->setTitle(tr("Object"));
    //: the length unit the mesh file's coordinates are in; changing it rescales the object
    unitCaption_->setText(tr("Unit of the mesh file"));
    //: the object's bounding box, in metres
    sizeCaption_->setText(tr("Size (m)"));
    showUnit();
    showObjectSize(extent_);
    showPlaceholders();
    //: mass of the object in kilograms; empty uses the density
    setCaption("mass", tr("Mass (kg)"));
    //: density in kilograms per cubic metre, used when no mass is given
    setCaption("density", tr("Density (kg/m\u00b3)"));
    comOverride_->setText(tr("Override the centre of mass"));
    for (const char* axis : {"x", "y", "z"})
        //: a coordinate of the centre of mass in the object frame, metres
        setCaption(QStringLiteral("com.%1").arg(axis), tr("Centre of mass %1 (m)").arg(axis));

    //: a wrench the fingers apply to the object besides the force that holds its weight
    wrench_->setTitle(tr("Extra wrench from the fingers"));
    //: below the extra-wrench title: what the wrench is and its frame
    wrenchNote_->setText(
        tr("Applied besides the force that holds the weight, in the world frame."));
    //: components of the extra force (N) and moment (N·m) in the world frame
    const QString labels[] = {tr("Fx (N)"),        tr("Fy (N)"),        tr("Fz (N)"),
                              tr("Mx (N\u00b7m)"), tr("My (N\u00b7m)"), tr("Mz (N\u00b7m)")};
    for (int i = 0; i < 6; ++i) setCaption(QStringLiteral("wrench.%1").arg(i), labels[i]);

    fingers_->setTitle(tr("Fingers"));
    for (int j = 0; j < 3; ++j) {
        const QString k = QStringLiteral("finger%1.").arg(j + 1);
        //: largest force the finger can apply, newtons; empty means unlimited
        setCaption(k + "maxForce", tr("Finger %1 force limit (N)").arg(j + 1));
        setCaption(k + "radius", tr("Finger %1 capsule radius (m)").arg(j + 1));
        setCaption(k + "length", tr("Finger %1 capsule length (m)").arg(j + 1));
    }

    display_->setTitle(tr("Display"));
    const std::pair<const char*, QString> entries[] = {
        {"cones", tr("Friction cones")},
        {"manipulationForces", tr("Manipulation forces")},
        {"internalForces", tr("Internal forces")},
        {"finalForces", tr("Final forces")},
        {"basis", tr("Internal-force basis")},
        {"screwAxis", tr("Screw axis")},
        {"grid", tr("Ground grid")},
        {"axes", tr("Axes")},
        {"fingers", tr("Finger capsules")},
        {"gizmo", tr("Rotation gizmo")},
        //: the legend over the 3D view: when off, only its first line (k) is shown
        {"legendDetails", tr("Legend explanations")},
        //: the scene's hand (its links, joint marks and reach lines) in the 3D view
        {"hand", tr("Hand")}};
    for (const auto& [key, label] : entries)
        if (QCheckBox* c = toggle(QString::fromLatin1(key))) c->setText(label);
}

void ParametersPanel::setCaption(const QString& key, const QString& text) {
    for (const Binding& b : bindings_)
        if (b.key == key) b.caption->setText(text);
}

NumberField* ParametersPanel::bind(QFormLayout* form, const QString& key, NumberField* f, Get get,
                                   Set set) {
    f->setObjectName(key);
    auto* caption = new QLabel;
    caption->setBuddy(f->editor());
    form->addRow(caption, f);
    bindings_.push_back({key, f, caption, get});
    connect(f, &NumberField::committed, this, [this, set, caption](std::optional<double> v) {
        scene::Scene next = scene_;
        set(next, v);
        scene_ = next;
        // The caption is retranslated with the panel; it lives as long as the window and its
        // history.
        emit sceneEdited(next, [caption = QPointer<QLabel>(caption)] {
            return tr("Change %1").arg(caption ? caption->text() : QString());
        });
    });
    return f;
}

QWidget* ParametersPanel::frictionGroup() {
    friction_ = new QGroupBox;
    auto* form = new QFormLayout(friction_);
    bind(
        form, "mu0", new NumberField(NumberField::range(0.0, 10.0), 3, false),
        [](const scene::Scene& s) { return std::optional(s.friction.mu0); },
        [](scene::Scene& s, std::optional<double> v) { s.friction.mu0 = *v; });
    bind(
        form, "sf", new NumberField(NumberField::range(0.0, 1.0), 3, false),
        [](const scene::Scene& s) { return std::optional(s.friction.safetyFactor); },
        [](scene::Scene& s, std::optional<double> v) { s.friction.safetyFactor = *v; });
    return friction_;
}

QWidget* ParametersPanel::objectGroup() {
    object_ = new QGroupBox;
    auto* form = new QFormLayout(object_);
    unit_ = new QComboBox;
    unit_->setObjectName("unit");
    unit_->setFocusPolicy(Qt::StrongFocus);  // not taken by the wheel (eventFilter)
    unit_->installEventFilter(this);
    for (scene::Units u : scene::kNamedUnits) unit_->addItem(QString(), scene::unitScale(u));
    unitCaption_ = new QLabel;
    unitCaption_->setBuddy(unit_);
    form->addRow(unitCaption_, unit_);
    // Chosen by the user only: showScene sets the current item without a signal.
    connect(unit_, &QComboBox::activated, this, [this](int i) {
        const double scale = unit_->itemData(i).toDouble();
        if (scale == scene_.object.unitScale) return;
        //: %1 a unit of length such as "inch (in)"
        emit unitEdited(scale, [scale] { return tr("Set the unit to %1").arg(unitText(scale)); });
    });
    size_ = new QLabel;
    size_->setObjectName("size");
    size_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    sizeCaption_ = new QLabel;
    form->addRow(sizeCaption_, size_);
    bind(
        form, "mass", new NumberField(NumberField::positive(), 4, true),
        [](const scene::Scene& s) { return s.object.massKg; },
        [](scene::Scene& s, std::optional<double> v) { s.object.massKg = v; });
    bind(
        form, "density", new NumberField(NumberField::positive(), 1, true),
        [](const scene::Scene& s) { return s.object.densityKgPerM3; },
        [](scene::Scene& s, std::optional<double> v) { s.object.densityKgPerM3 = v; });
    comOverride_ = new QCheckBox;
    comOverride_->setObjectName("comOverride");
    form->addRow(comOverride_);
    connect(comOverride_, &QCheckBox::toggled, this, [this](bool on) {
        if (on == scene_.object.centerOfMassOverride.has_value()) return;
        scene::Scene next = scene_;
        if (on)
            next.object.centerOfMassOverride = computed_.centerOfMass;  // from where it is now
        else
            next.object.centerOfMassOverride.reset();
        scene_ = next;
        emit sceneEdited(next, [] { return tr("Change the centre of mass"); });
    });
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        bind(
            form, QStringLiteral("com.%1").arg(axes[i]),
            new NumberField(NumberField::any(), 4, false),
            [i](const scene::Scene& s) {
                // empty without an override: the placeholder shows the computed one
                return s.object.centerOfMassOverride
                           ? std::optional((*s.object.centerOfMassOverride)[i])
                           : std::optional<double>();
            },
            [this, i](scene::Scene& s, std::optional<double> v) {
                if (!s.object.centerOfMassOverride)
                    s.object.centerOfMassOverride = computed_.centerOfMass;
                (*s.object.centerOfMassOverride)[i] = *v;
            });
    }
    return object_;
}

QWidget* ParametersPanel::wrenchGroup() {
    wrench_ = new QGroupBox;
    auto* form = new QFormLayout(wrench_);
    wrenchNote_ = new QLabel;
    wrenchNote_->setWordWrap(true);
    form->addRow(wrenchNote_);
    for (int i = 0; i < 6; ++i)
        bind(
            form, QStringLiteral("wrench.%1").arg(i), new NumberField(NumberField::any(), 3, false),
            [i](const scene::Scene& s) { return std::optional(s.externalWrench[i]); },
            [i](scene::Scene& s, std::optional<double> v) { s.externalWrench[i] = *v; });
    return wrench_;
}

QWidget* ParametersPanel::fingersGroup() {
    fingers_ = new QGroupBox;
    auto* form = new QFormLayout(fingers_);
    for (int j = 0; j < 3; ++j) {
        const QString k = QStringLiteral("finger%1.").arg(j + 1);
        bind(
            form, k + "maxForce", new NumberField(NumberField::positive(), 2, true),
            [j](const scene::Scene& s) { return s.fingers[j].maxForceNewton; },
            [j](scene::Scene& s, std::optional<double> v) { s.fingers[j].maxForceNewton = v; });
        // A capsule is at least as long as its two end caps (length >= 2 radius),
        // checked against the other field's committed value.
        const NumberField::Rule positive = NumberField::positive();
        bind(
            form, k + "radius",
            new NumberField(
                [this, j, positive](double v) {
                    if (QString why = positive(v); !why.isEmpty()) return why;
                    const double length = scene_.fingers[j].capsuleLength;
                    return 2 * v <= length
                               ? QString()
                               : tr("must be at most half the capsule length (%1 m), got %2")
                                     .arg(shortest(length / 2), shortest(v));
                },
                4, false),
            [j](const scene::Scene& s) { return std::optional(s.fingers[j].capsuleRadius); },
            [j](scene::Scene& s, std::optional<double> v) { s.fingers[j].capsuleRadius = *v; });
        bind(
            form, k + "length",
            new NumberField(
                [this, j, positive](double v) {
                    if (QString why = positive(v); !why.isEmpty()) return why;
                    const double radius = scene_.fingers[j].capsuleRadius;
                    return v >= 2 * radius
                               ? QString()
                               : tr("must be at least twice the capsule radius (%1 m), got %2")
                                     .arg(shortest(2 * radius), shortest(v));
                },
                4, false),
            [j](const scene::Scene& s) { return std::optional(s.fingers[j].capsuleLength); },
            [j](scene::Scene& s, std::optional<double> v) { s.fingers[j].capsuleLength = *v; });
    }
    return fingers_;
}

QWidget* ParametersPanel::displayGroup() {
    display_ = new QGroupBox;
    auto* column = new QVBoxLayout(display_);
    // The order of ViewOptions' flags below; the texts are set in retranslate().
    const char* keys[] = {"cones",          "manipulationForces",
                          "internalForces", "finalForces",
                          "basis",          "screwAxis",
                          "grid",           "axes",
                          "fingers",        "gizmo",
                          "legendDetails",  "hand"};
    for (const char* key : keys) {
        auto* c = new QCheckBox;
        c->setObjectName(QString::fromLatin1(key));
        column->addWidget(c);
        toggles_.emplace_back(QString::fromLatin1(key), c);
        connect(c, &QCheckBox::toggled, this, [this] {
            ViewOptions o;
            bool* flags[] = {&o.cones,          &o.manipulationForces,
                             &o.internalForces, &o.finalForces,
                             &o.basis,          &o.screwAxis,
                             &o.grid,           &o.axes,
                             &o.fingers,        &o.gizmo,
                             &o.legendDetails,  &o.hand};
            for (std::size_t i = 0; i < toggles_.size(); ++i)
                *flags[i] = toggles_[i].second->isChecked();
            options_ = o;
            emit viewOptionsEdited(o);
        });
    }
    return display_;
}

void ParametersPanel::showScene(const scene::Scene& s) {
    scene_ = s;
    for (const Binding& b : bindings_) b.field->setValue(b.get(s));
    const QSignalBlocker block(comOverride_);
    comOverride_->setChecked(s.object.centerOfMassOverride.has_value());
    showUnit();
    showPlaceholders();
}

QString ParametersPanel::unitText(double unitScale) {
    if (const auto u = scene::unitsOfScale(unitScale)) switch (*u) {
            //: a unit of length of the mesh file's coordinates, with its symbol
            case scene::Units::Metre:
                return tr("metre (m)");
            //: a unit of length of the mesh file's coordinates, with its symbol (25.4 mm)
            case scene::Units::Inch:
                return tr("inch (in)");
            //: a unit of length of the mesh file's coordinates, with its symbol
            case scene::Units::Centimetre:
                return tr("centimetre (cm)");
            //: a unit of length of the mesh file's coordinates, with its symbol
            case scene::Units::Millimetre:
                return tr("millimetre (mm)");
            case scene::Units::Auto:
                break;
        }
    //: a scene's unit that is none of the named ones: %1 metres per unit of the mesh file's
    //: coordinates
    return tr("custom: %1 m per unit").arg(shortest(unitScale));
}

void ParametersPanel::showUnit() {
    const QSignalBlocker block(unit_);
    const int named = int(scene::kNamedUnits.size());
    while (unit_->count() > named) unit_->removeItem(named);
    const double scale = scene_.object.unitScale;
    int index = -1;
    for (int i = 0; i < named; ++i)
        if (scene::unitScale(scene::kNamedUnits[i]) == scale)
            index = i;  // exactly: 0.0254 is inches, 0.025 is not
    if (index < 0) {
        unit_->addItem(QString(), scale);
        index = named;
    }
    for (int i = 0; i < unit_->count(); ++i)
        unit_->setItemText(i, unitText(unit_->itemData(i).toDouble()));
    unit_->setCurrentIndex(index);
}

void ParametersPanel::showObjectSize(const Eigen::Vector3d& extent) {
    extent_ = extent;
    const QLocale loc;
    //: the object's bounding-box sides along x, y and z, in metres
    size_->setText(tr("%1 \u00d7 %2 \u00d7 %3")
                       .arg(loc.toString(extent.x(), 'g', 4), loc.toString(extent.y(), 'g', 4),
                            loc.toString(extent.z(), 'g', 4)));
}

void ParametersPanel::showComputed(const scene::MassProperties& props) {
    computed_ = props;
    showPlaceholders();
}

void ParametersPanel::showPlaceholders() {
    const scene::ObjectDesc& o = scene_.object;
    //: the mass the object gets from its density and volume, in kg
    field("mass")->setPlaceholder(
        o.massKg ? QString()
                 : tr("%1 from the density").arg(formatNumber(scene::objectMass(o, computed_), 4)));
    //: the density used when neither mass nor density is given, in kg/m³
    field("density")->setPlaceholder(
        o.massKg || o.densityKgPerM3
            ? QString()
            : tr("%1 (default)").arg(formatNumber(scene::kDefaultDensityKgPerM3, 1)));
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
        //: the centre-of-mass coordinate computed from the mesh, in metres
        field(QStringLiteral("com.%1").arg(axes[i]))
            ->setPlaceholder(tr("%1 (computed)").arg(formatNumber(computed_.centerOfMass[i], 4)));
}

void ParametersPanel::showViewOptions(const ViewOptions& o) {
    options_ = o;
    const bool flags[] = {o.cones,          o.manipulationForces,
                          o.internalForces, o.finalForces,
                          o.basis,          o.screwAxis,
                          o.grid,           o.axes,
                          o.fingers,        o.gizmo,
                          o.legendDetails,  o.hand};
    for (std::size_t i = 0; i < toggles_.size(); ++i) {
        const QSignalBlocker block(toggles_[i].second);
        toggles_[i].second->setChecked(flags[i]);
    }
}

NumberField* ParametersPanel::field(const QString& key) const {
    for (const Binding& b : bindings_)
        if (b.key == key) return b.field;
    return nullptr;
}

QCheckBox* ParametersPanel::toggle(const QString& key) const {
    for (const auto& [k, c] : toggles_)
        if (k == key) return c;
    return nullptr;
}

}  // namespace trigrasp::widgets
