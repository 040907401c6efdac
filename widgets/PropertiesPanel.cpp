#include "PropertiesPanel.h"

#include "EmptyState.h"
#include "EntityId.h"
#include "SceneDocument.h"

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QStackedLayout>

#include <cmath>
#include <numbers>

namespace hbf::gui {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

template <typename T>
const T* findIn(const std::vector<T>& items, const std::string& id) {
    for (const T& x : items) {
        if (x.id == id) return &x;
    }
    return nullptr;
}
}  // namespace

PropertiesPanel::PropertiesPanel(QWidget* parent) : QWidget(parent) {
    stack_ = new QStackedLayout(this);
    empty_ = new EmptyState(tr("Nothing selected"),
                            tr("Select something in the Scene tree or the 3D view to edit its "
                               "pose, size and colour."),
                            this);
    stack_->addWidget(empty_);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    stack_->addWidget(scroll);
    form_ = new QWidget;
    scroll->setWidget(form_);
    layout_ = new QFormLayout(form_);
    layout_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    stack_->setCurrentWidget(empty_);
}

void PropertiesPanel::setDocument(SceneDocument* document) {
    if (document_) document_->disconnect(this);
    document_ = document;
    entity_.clear();
    if (document_) {
        connect(document_, &SceneDocument::selectionChanged, this, &PropertiesPanel::rebuild);
        connect(document_, &SceneDocument::structureChanged, this, &PropertiesPanel::rebuild);
        connect(document_, &SceneDocument::sceneChanged, this, &PropertiesPanel::refresh);
    }
    rebuild();
}

QDoubleSpinBox* PropertiesPanel::field(const QString& name) const {
    for (const auto& [n, spin] : fields_) {
        if (n == name) return spin;
    }
    return nullptr;
}

QDoubleSpinBox* PropertiesPanel::addSpin(const QString& name, const QString& label, double min,
                                         double max, double step, int decimals,
                                         const QString& suffix) {
    auto* spin = new QDoubleSpinBox(form_);
    spin->setObjectName(name);
    spin->setRange(min, max);
    spin->setSingleStep(step);
    spin->setDecimals(decimals);
    spin->setSuffix(suffix);
    // Commit on Enter, focus loss or arrows, not on every keystroke.
    spin->setKeyboardTracking(false);
    spin->installEventFilter(this);
    layout_->addRow(label, spin);
    fields_.append({name, spin});
    return spin;
}

bool PropertiesPanel::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent*>(event)->key();
        // After the field has handled Enter (applied its value): queued, so it runs after.
        if (key == Qt::Key_Return || key == Qt::Key_Enter)
            QMetaObject::invokeMethod(this, &PropertiesPanel::fieldEntered, Qt::QueuedConnection);
    }
    return QWidget::eventFilter(watched, event);
}

void PropertiesPanel::rebuild() {
    clearRows();
    entity_ = document_ ? document_->selection() : QString();
    const EntityId e = EntityId::parse(entity_);
    if (!document_ || !e.valid() || e.kind == EntityId::Kind::Goal ||
        !document_->hasEntity(entity_)) {
        stack_->setCurrentWidget(empty_);
        return;
    }
    const scene::Scene& s = document_->scene();
    addIdentityRows(e, s);
    if (e.kind != EntityId::Kind::Region) addPoseRows();
    const scene::ShapeSpec* shape = nullptr;
    if (e.kind == EntityId::Kind::Fixture) shape = &findIn(s.fixtures, e.id)->shape;
    if (e.kind == EntityId::Kind::Object) shape = &findIn(s.objects, e.id)->shape;
    if (shape) addShapeRows(*shape);
    if (e.kind == EntityId::Kind::Region)
        addBoundsRows(findIn(s.regions, e.id)->kind == scene::Region::Kind::Volume);
    if (e.kind != EntityId::Kind::Robot) addAppearanceRows();
    stack_->setCurrentIndex(1);
    refresh();
}

void PropertiesPanel::clearRows() {
    // Deferred deletion: a rebuild can be triggered from inside one of these widgets' signals
    // (a rename committed by the id field).
    while (layout_->rowCount() > 0) {
        const QFormLayout::TakeRowResult row = layout_->takeRow(0);
        for (QLayoutItem* item : {row.labelItem, row.fieldItem}) {
            if (!item) continue;
            if (QWidget* w = item->widget()) {
                w->hide();
                w->deleteLater();
            }
            delete item;
        }
    }
    fields_.clear();
    id_ = nullptr;
    kind_ = nullptr;
    error_ = nullptr;
    colour_ = nullptr;
}

// The id (the robot's model, read-only), the line for a refused edit, and the kind.
void PropertiesPanel::addIdentityRows(const EntityId& e, const scene::Scene& s) {
    id_ = new QLineEdit(form_);
    id_->setObjectName(QStringLiteral("id"));
    if (e.kind == EntityId::Kind::Robot) {
        id_->setText(QString::fromStdString(s.robot.model.empty() ? s.robot.urdf : s.robot.model));
        id_->setReadOnly(true);
    } else {
        id_->setText(QString::fromStdString(e.id));
        connect(id_, &QLineEdit::editingFinished, this, &PropertiesPanel::commitRename);
        id_->installEventFilter(this);
    }
    layout_->addRow(e.kind == EntityId::Kind::Robot ? tr("Robot") : tr("Id"), id_);
    error_ = new QLabel(form_);
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #c0392b"));
    error_->hide();
    layout_->addRow(error_);
    kind_ = new QLabel(form_);
    layout_->addRow(tr("Kind"), kind_);
}

void PropertiesPanel::addPoseRows() {
    for (const char* axis : {"x", "y", "z"}) {
        auto* spin = addSpin(QString::fromLatin1(axis), QString::fromLatin1(axis), -10, 10, 0.01, 4,
                             tr(" m"));
        connect(spin, &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::commitPose);
    }
    for (const char* angle : {"roll", "pitch", "yaw"}) {
        auto* spin = addSpin(QString::fromLatin1(angle), QString::fromLatin1(angle), -180, 180, 5,
                             2, tr(" °"));
        spin->setWrapping(true);
        connect(spin, &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::commitPose);
    }
}

void PropertiesPanel::addShapeRows(const scene::ShapeSpec& shape) {
    auto addSize = [this](const QString& name, const QString& label, double max, double step) {
        connect(addSpin(name, label, 0.001, max, step, 4, tr(" m")), &QDoubleSpinBox::valueChanged,
                this, &PropertiesPanel::commitShape);
    };
    switch (shape.shape.kind) {
        case geometry::ShapeKind::Box:
            for (const char* axis : {"X", "Y", "Z"}) {
                addSize(QStringLiteral("size") + QLatin1String(axis),
                        tr("size %1").arg(QString::fromLatin1(axis).toLower()), 10, 0.01);
            }
            break;
        case geometry::ShapeKind::Cylinder:
        case geometry::ShapeKind::Capsule:
            addSize(QStringLiteral("radius"), tr("radius"), 5, 0.005);
            addSize(QStringLiteral("length"), tr("length"), 10, 0.01);
            break;
        case geometry::ShapeKind::Sphere:
            addSize(QStringLiteral("radius"), tr("radius"), 5, 0.005);
            break;
        case geometry::ShapeKind::Mesh: {
            auto* path = new QLabel(QString::fromStdString(shape.shape.meshPath), form_);
            path->setTextInteractionFlags(Qt::TextSelectableByMouse);
            path->setWordWrap(true);
            layout_->addRow(tr("mesh"), path);
            break;
        }
    }
}

// A region's corners: x and y of a surface region, x, y and z of a volume.
void PropertiesPanel::addBoundsRows(bool volume) {
    QStringList names{QStringLiteral("minX"), QStringLiteral("minY"), QStringLiteral("maxX"),
                      QStringLiteral("maxY")};
    if (volume)
        names = {QStringLiteral("minX"), QStringLiteral("minY"), QStringLiteral("minZ"),
                 QStringLiteral("maxX"), QStringLiteral("maxY"), QStringLiteral("maxZ")};
    for (const QString& n : names) {
        const QString label = n.left(3) + QLatin1Char(' ') + n.right(1).toLower();
        connect(addSpin(n, label, -10, 10, 0.01, 4, tr(" m")), &QDoubleSpinBox::valueChanged, this,
                &PropertiesPanel::commitBounds);
    }
}

void PropertiesPanel::addAppearanceRows() {
    colour_ = new QPushButton(form_);
    colour_->setObjectName(QStringLiteral("colour"));
    connect(colour_, &QPushButton::clicked, this, [this] {
        const QColor chosen =
            QColorDialog::getColor(colour_->property("colour").value<QColor>(), this, tr("Colour"));
        if (chosen.isValid()) applyColor(chosen);
    });
    layout_->addRow(tr("colour"), colour_);
    connect(addSpin(QStringLiteral("alpha"), tr("opacity"), 0, 1, 0.05, 2, {}),
            &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::commitAlpha);
}

void PropertiesPanel::refresh() {
    if (!document_ || entity_.isEmpty()) return;
    if (entity_ != document_->selection()) return;  // a rebuild is coming
    const EntityId e = EntityId::parse(entity_);
    const scene::Scene& s = document_->scene();
    auto set = [this](const QString& name, double value) {
        if (QDoubleSpinBox* spin = field(name)) {
            const QSignalBlocker block(spin);
            spin->setValue(value);
        }
    };
    const scene::ScenePose* pose = nullptr;
    const scene::ShapeSpec* shape = nullptr;
    const scene::Color* colour = nullptr;
    QString kind;
    switch (e.kind) {
        case EntityId::Kind::Robot:
            pose = &s.robot.base;
            kind = tr("robot base pose");
            break;
        case EntityId::Kind::Fixture:
            if (const auto* f = findIn(s.fixtures, e.id)) {
                pose = &f->pose;
                shape = &f->shape;
                colour = &f->color;
                kind = tr("%1 fixture").arg(QString::fromLatin1(scene::toString(f->role)));
            }
            break;
        case EntityId::Kind::Object:
            if (const auto* o = findIn(s.objects, e.id)) {
                pose = &o->pose;
                shape = &o->shape;
                colour = &o->color;
                kind = tr("movable %1").arg(QString::fromLatin1(geometry::toString(o->shape.shape.kind)));
            }
            break;
        case EntityId::Kind::Region:
            if (const auto* r = findIn(s.regions, e.id)) {
                colour = &r->color;
                kind = tr("%1 region").arg(QString::fromLatin1(scene::toString(r->role)));
                if (!r->fixture.empty()) kind += tr(" on %1").arg(QString::fromStdString(r->fixture));
                for (int i = 0; i < 3; ++i) {
                    const QString axis = QString(QLatin1Char("XYZ"[i]));
                    set(QStringLiteral("min") + axis, r->min[i]);
                    set(QStringLiteral("max") + axis, r->max[i]);
                }
            }
            break;
        default: return;
    }
    if (kind_) kind_->setText(kind);
    if (id_ && e.kind != EntityId::Kind::Robot && !id_->hasFocus()) {
        id_->setText(QString::fromStdString(e.id));
    }
    if (pose) {
        const geometry::Pose p = pose->isometry();
        const Eigen::Vector3d rpy = SceneDocument::rpyOf(p);
        set(QStringLiteral("x"), p.translation().x());
        set(QStringLiteral("y"), p.translation().y());
        set(QStringLiteral("z"), p.translation().z());
        set(QStringLiteral("roll"), rpy[0] * kDeg);
        set(QStringLiteral("pitch"), rpy[1] * kDeg);
        set(QStringLiteral("yaw"), rpy[2] * kDeg);
    }
    if (shape) {
        set(QStringLiteral("sizeX"), shape->shape.size.x());
        set(QStringLiteral("sizeY"), shape->shape.size.y());
        set(QStringLiteral("sizeZ"), shape->shape.size.z());
        set(QStringLiteral("radius"), shape->shape.radius);
        set(QStringLiteral("length"), shape->shape.length);
    }
    if (colour && colour_) {
        const QColor c = QColor::fromRgbF(float(colour->r), float(colour->g), float(colour->b));
        colour_->setProperty("colour", c);
        colour_->setText(c.name());
        colour_->setStyleSheet(QStringLiteral("background-color: %1; color: %2")
                                   .arg(c.name(), qGray(c.rgb()) > 128 ? "black" : "white"));
        set(QStringLiteral("alpha"), colour->a);
    }
}

void PropertiesPanel::commitPose() {
    if (!document_) return;
    const Eigen::Vector3d xyz(field(QStringLiteral("x"))->value(), field(QStringLiteral("y"))->value(),
                              field(QStringLiteral("z"))->value());
    const Eigen::Vector3d rpy(field(QStringLiteral("roll"))->value() / kDeg,
                              field(QStringLiteral("pitch"))->value() / kDeg,
                              field(QStringLiteral("yaw"))->value() / kDeg);
    document_->setPose(entity_, xyz, rpy);
}

void PropertiesPanel::commitShape() {
    if (!document_) return;
    const EntityId e = EntityId::parse(entity_);
    const scene::Scene& s = document_->scene();
    scene::ShapeSpec spec;
    if (e.kind == EntityId::Kind::Fixture) spec = findIn(s.fixtures, e.id)->shape;
    else if (e.kind == EntityId::Kind::Object) spec = findIn(s.objects, e.id)->shape;
    else return;
    auto value = [this](const char* name, double fallback) {
        QDoubleSpinBox* spin = field(QString::fromLatin1(name));
        return spin ? spin->value() : fallback;
    };
    geometry::Shape& g = spec.shape;
    g.size = {value("sizeX", g.size.x()), value("sizeY", g.size.y()), value("sizeZ", g.size.z())};
    g.radius = value("radius", g.radius);
    g.length = value("length", g.length);
    document_->setShape(entity_, spec);
}

void PropertiesPanel::commitBounds() {
    if (!document_) return;
    auto value = [this](const QString& name) {
        QDoubleSpinBox* spin = field(name);
        return spin ? spin->value() : 0.0;
    };
    const Eigen::Vector3d min(value(QStringLiteral("minX")), value(QStringLiteral("minY")),
                              value(QStringLiteral("minZ")));
    const Eigen::Vector3d max(value(QStringLiteral("maxX")), value(QStringLiteral("maxY")),
                              value(QStringLiteral("maxZ")));
    if (!document_->setRegionBounds(entity_, min, max)) refresh();  // refused: show what is kept
}

void PropertiesPanel::applyColor(const QColor& colour) {
    if (!document_) return;
    QDoubleSpinBox* alpha = field(QStringLiteral("alpha"));
    document_->setColor(entity_, scene::Color{colour.redF(), colour.greenF(), colour.blueF(),
                                              alpha ? alpha->value() : 1.0});
}

void PropertiesPanel::commitAlpha() {
    if (!colour_) return;
    applyColor(colour_->property("colour").value<QColor>());
}

void PropertiesPanel::commitRename() {
    if (!document_ || !id_) return;
    QString why;
    const QString text = id_->text().trimmed();
    if (document_->renameEntity(entity_, text, &why) || why.isEmpty()) {
        error_->hide();
        return;
    }
    error_->setText(why);
    error_->show();
    id_->setText(QString::fromStdString(EntityId::parse(entity_).id));
}

}  // namespace hbf::gui
