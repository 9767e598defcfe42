// The parameters of the open grasp: friction, the object's unit, mass and
// centre of mass, external wrench, finger limits and capsules, and the
// display toggles. Each accepted edit is announced as a whole new Scene (a
// unit as its scale: the document rescales the object), so the caller can
// apply it through the undo stack; refused values show their reason next to
// the field.
#pragma once

#include <QWidget>
#include <functional>
#include <optional>
#include <vector>

#include "scene/MassProperties.h"
#include "scene/Scene.h"
#include "viewport/ViewState.h"

class QCheckBox;
class QComboBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QScrollArea;

namespace trigrasp::widgets {

class NumberField;

class ParametersPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParametersPanel(QWidget* parent = nullptr);

    void showScene(const scene::Scene& scene);
    /// What the object's empty fields stand for: the mass from the density
    /// (or the default density) and the computed centre of mass.
    void showComputed(const scene::MassProperties& props);
    /// The object's bounding-box sides in metres, next to its unit.
    void showObjectSize(const Eigen::Vector3d& extentMetres);
    /// The unit of a scale (file units to metres) in the current language:
    /// "millimetre (mm)", "inch (in)", ... or, for a scale that is none of
    /// them, "custom: 0.005 m per unit". The unit chooser ("unit") has one
    /// item per scene::kNamedUnits, its scale as the item's data, and a
    /// custom scene scale as one more while it is the scene's.
    static QString unitText(double unitScale);
    void showViewOptions(const ViewOptions& options);
    /// The field bound to a parameter key ("mu0", "sf", "mass", "finger2.maxForce", ...).
    NumberField* field(const QString& key) const;
    QCheckBox* toggle(const QString& key) const;

protected:
    void changeEvent(QEvent* e) override;
    bool eventFilter(QObject* watched, QEvent* e) override;

signals:
    /// DESCRIBE names the edit in the language of the moment ("Change μ0").
    void sceneEdited(const trigrasp::scene::Scene& scene, const std::function<QString()>& describe);
    void viewOptionsEdited(const trigrasp::widgets::ViewOptions& options);
    /// The user chose another unit for the object: UNITSCALE file units to metres.
    void unitEdited(double unitScale, const std::function<QString()>& describe);

private:
    using Get = std::function<std::optional<double>(const scene::Scene&)>;
    using Set = std::function<void(scene::Scene&, std::optional<double>)>;
    struct Binding {
        QString key;
        NumberField* field;
        QLabel* caption;
        Get get;
    };
    NumberField* bind(QFormLayout* form, const QString& key, NumberField* field, Get get, Set set);
    void retranslate();
    void showPlaceholders();
    void showUnit();
    void setCaption(const QString& key, const QString& text);
    QWidget* frictionGroup();
    QWidget* objectGroup();
    QWidget* wrenchGroup();
    QWidget* fingersGroup();
    QWidget* displayGroup();

    scene::Scene scene_;
    scene::MassProperties computed_;
    ViewOptions options_;
    std::vector<Binding> bindings_;
    QGroupBox* friction_ = nullptr;
    QGroupBox* object_ = nullptr;
    QGroupBox* wrench_ = nullptr;
    QLabel* wrenchNote_ = nullptr;
    class ColumnScroll;
    QScrollArea* scroll_ = nullptr;
    QGroupBox* fingers_ = nullptr;
    QGroupBox* display_ = nullptr;
    QCheckBox* comOverride_ = nullptr;
    QComboBox* unit_ = nullptr;
    QLabel* unitCaption_ = nullptr;
    QLabel* size_ = nullptr;
    QLabel* sizeCaption_ = nullptr;
    Eigen::Vector3d extent_ = Eigen::Vector3d::Zero();
    std::vector<std::pair<QString, QCheckBox*>> toggles_;
};

}  // namespace trigrasp::widgets
