// The parameters of the open grasp: friction, mass, centre of mass, external
// wrench, finger limits and capsules, and the display toggles. Each accepted
// edit is announced as a whole new Scene, so the caller can apply it through
// the undo stack; refused values show their reason next to the field.
#pragma once

#include "scene/MassProperties.h"
#include "scene/Scene.h"
#include "viewport/ViewState.h"

#include <QWidget>
#include <functional>
#include <optional>
#include <vector>

class QCheckBox;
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
    void showViewOptions(const ViewOptions& options);
    /// The field bound to a parameter key ("mu0", "sf", "mass", "finger2.maxForce", ...).
    NumberField* field(const QString& key) const;
    QCheckBox* toggle(const QString& key) const;

protected:
    void changeEvent(QEvent* e) override;

signals:
    /// DESCRIBE names the edit in the language of the moment ("Change μ0").
    void sceneEdited(const trigrasp::scene::Scene& scene, const std::function<QString()>& describe);
    void viewOptionsEdited(const trigrasp::widgets::ViewOptions& options);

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
    std::vector<std::pair<QString, QCheckBox*>> toggles_;
};

}  // namespace trigrasp::widgets
