#pragma once

#include <QPointer>
#include <QWidget>

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QStackedLayout;

namespace hbf::scene {
struct Scene;
struct ShapeSpec;
}  // namespace hbf::scene

namespace hbf::gui {

class EmptyState;
struct EntityId;
class SceneDocument;

// The Properties dock: numeric editing of the selected entity — id, pose (x, y, z in metres;
// roll, pitch, yaw in degrees), size (box extents, radius, length), region bounds, colour and
// opacity. Every change is an undoable document edit; typing into one field merges into one step.
class PropertiesPanel : public QWidget {
    Q_OBJECT
public:
    explicit PropertiesPanel(QWidget* parent = nullptr);

    void setDocument(SceneDocument* document);

    // The editor of one property by name ("id", "x", "y", "z", "roll", "pitch", "yaw", "sizeX",
    // "sizeY", "sizeZ", "radius", "length", "minX", ... "maxZ", "alpha"), or nullptr (tests).
    QDoubleSpinBox* field(const QString& name) const;
    QLineEdit* idEditor() const { return id_; }
    // Applies a colour as the colour button does (the dialog itself is modal).
    void applyColor(const QColor& colour);

signals:
    // Enter was pressed in a field and its value applied: the window gives the focus back to the
    // 3D view, so the next keys (F, Delete, Ctrl+Z) act on the scene.
    void fieldEntered();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    // Rebuilds the form for the selected entity, row group by row group.
    void rebuild();
    void clearRows();
    void addIdentityRows(const EntityId& e, const scene::Scene& s);
    void addPoseRows();
    void addShapeRows(const scene::ShapeSpec& shape);
    void addBoundsRows(bool volume);
    void addAppearanceRows();
    void refresh();
    QDoubleSpinBox* addSpin(const QString& name, const QString& label, double min, double max,
                            double step, int decimals, const QString& suffix);
    void commitPose();
    void commitShape();
    void commitBounds();
    void commitAlpha();
    void commitRename();

    QPointer<SceneDocument> document_;
    QString entity_;
    QStackedLayout* stack_ = nullptr;
    EmptyState* empty_ = nullptr;
    QWidget* form_ = nullptr;
    QFormLayout* layout_ = nullptr;
    QLineEdit* id_ = nullptr;
    QLabel* kind_ = nullptr;
    QLabel* error_ = nullptr;
    QPushButton* colour_ = nullptr;
    QList<QPair<QString, QDoubleSpinBox*>> fields_;
};

}  // namespace hbf::gui
