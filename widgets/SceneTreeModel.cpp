#include "SceneTreeModel.h"

#include "EntityId.h"
#include "SceneDocument.h"

#include <QColor>

namespace hbf::gui {

namespace {
// internalId: 0 for the top-level rows, group row + 1 for an entity under a group.
constexpr quintptr kTop = 0;

QColor toQColor(const scene::Color& c) { return QColor::fromRgbF(float(c.r), float(c.g), float(c.b)); }

QString shapeText(const scene::ShapeSpec& s) {
    return QString::fromLatin1(geometry::toString(s.shape.kind));
}
}  // namespace

SceneTreeModel::SceneTreeModel(QObject* parent) : QAbstractItemModel(parent) {}

void SceneTreeModel::setDocument(SceneDocument* document) {
    beginResetModel();
    if (document_) document_->disconnect(this);
    document_ = document;
    if (document_) {
        connect(document_, &SceneDocument::structureChanged, this, [this] {
            beginResetModel();
            endResetModel();
        });
        connect(document_, &SceneDocument::sceneChanged, this, [this] {
            for (int g = 0; g < GroupCount; ++g) {
                const QModelIndex groupIndex = index(g, 0);
                emit dataChanged(groupIndex, index(g, 1));
                const int n = childCount(g);
                if (n > 0) emit dataChanged(index(0, 0, groupIndex), index(n - 1, 1, groupIndex));
            }
        });
    }
    endResetModel();
}

int SceneTreeModel::childCount(int group) const {
    if (!document_) return 0;
    const scene::Scene& s = document_->scene();
    switch (group) {
        case FixturesRow: return static_cast<int>(s.fixtures.size());
        case RegionsRow: return static_cast<int>(s.regions.size());
        case ObjectsRow: return static_cast<int>(s.objects.size());
        default: return 0;
    }
}

QModelIndex SceneTreeModel::index(int row, int column, const QModelIndex& parent) const {
    if (column < 0 || column >= columnCount(parent) || row < 0) return {};
    if (!parent.isValid()) {
        return row < GroupCount ? createIndex(row, column, kTop) : QModelIndex();
    }
    if (parent.internalId() != kTop || row >= childCount(parent.row())) return {};
    return createIndex(row, column, quintptr(parent.row() + 1));
}

QModelIndex SceneTreeModel::parent(const QModelIndex& child) const {
    if (!child.isValid() || child.internalId() == kTop) return {};
    return createIndex(int(child.internalId() - 1), 0, kTop);
}

int SceneTreeModel::rowCount(const QModelIndex& parent) const {
    if (!document_) return 0;
    if (!parent.isValid()) return GroupCount;
    if (parent.column() != 0 || parent.internalId() != kTop) return 0;
    return childCount(parent.row());
}

int SceneTreeModel::columnCount(const QModelIndex&) const { return 2; }

QString SceneTreeModel::entityAt(const QModelIndex& index) const {
    if (!index.isValid() || !document_) return {};
    if (index.internalId() == kTop) return index.row() == RobotRow ? EntityId::robot() : QString();
    const scene::Scene& s = document_->scene();
    const auto row = static_cast<std::size_t>(index.row());
    switch (int(index.internalId() - 1)) {
        case FixturesRow: return EntityId::fixture(s.fixtures[row].id);
        case RegionsRow: return EntityId::region(s.regions[row].id);
        case ObjectsRow: return EntityId::object(s.objects[row].id);
        default: return {};
    }
}

QModelIndex SceneTreeModel::indexOf(const QString& entity) const {
    if (!document_) return {};
    const EntityId e = EntityId::parse(entity);
    const scene::Scene& s = document_->scene();
    auto find = [&](const auto& items, int group) -> QModelIndex {
        for (std::size_t i = 0; i < items.size(); ++i) {
            if (items[i].id == e.id) return index(int(i), 0, index(group, 0));
        }
        return {};
    };
    switch (e.kind) {
        case EntityId::Kind::Robot: return index(RobotRow, 0);
        case EntityId::Kind::Fixture: return find(s.fixtures, FixturesRow);
        case EntityId::Kind::Region: return find(s.regions, RegionsRow);
        case EntityId::Kind::Object: return find(s.objects, ObjectsRow);
        default: return {};
    }
}

QVariant SceneTreeModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !document_) return {};
    const scene::Scene& s = document_->scene();
    if (index.internalId() == kTop) {
        if (role == EntityRole) return entityAt(index);
        const int row = index.row();
        if (row == RobotRow && findings_.count("robot")) {
            if (role == Qt::ForegroundRole) return QColor(0xb0, 0x00, 0x20);
            if (role == Qt::ToolTipRole) return findings_.at("robot");
        }
        if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
        if (index.column() == 1) {
            if (row == RobotRow) {
                return QString::fromStdString(s.robot.model.empty() ? s.robot.urdf : s.robot.model);
            }
            return childCount(row);
        }
        switch (row) {
            case RobotRow: return tr("Robot");
            case FixturesRow: return tr("Fixtures");
            case RegionsRow: return tr("Regions");
            case ObjectsRow: return tr("Objects");
        }
        return {};
    }
    const auto row = static_cast<std::size_t>(index.row());
    const int group = int(index.internalId() - 1);
    std::string id;
    QString kind;
    QColor colour;
    switch (group) {
        case FixturesRow:
            id = s.fixtures[row].id;
            kind = QStringLiteral("%1 (%2)").arg(
                QString::fromLatin1(scene::toString(s.fixtures[row].role)),
                shapeText(s.fixtures[row].shape));
            colour = toQColor(s.fixtures[row].color);
            break;
        case RegionsRow:
            id = s.regions[row].id;
            kind = QStringLiteral("%1 %2").arg(
                QString::fromLatin1(scene::toString(s.regions[row].role)),
                s.regions[row].kind == scene::Region::Kind::Area ? tr("area") : tr("volume"));
            colour = toQColor(s.regions[row].color);
            break;
        case ObjectsRow:
            id = s.objects[row].id;
            kind = shapeText(s.objects[row].shape);
            colour = toQColor(s.objects[row].color);
            break;
        default: return {};
    }
    switch (role) {
        case Qt::DisplayRole:
            return index.column() == 0 ? QString::fromStdString(id) : kind;
        case Qt::EditRole:
            return index.column() == 0 ? QVariant(QString::fromStdString(id)) : QVariant();
        case Qt::DecorationRole: return index.column() == 0 ? QVariant(colour) : QVariant();
        case Qt::ForegroundRole:
            return findings_.count(id) ? QVariant(QColor(0xb0, 0x00, 0x20)) : QVariant();
        case Qt::ToolTipRole: {
            const QString base = QStringLiteral("%1 — %2").arg(QString::fromStdString(id), kind);
            const auto f = findings_.find(id);
            return f == findings_.end() ? base : base + QLatin1Char('\n') + f->second;
        }
        case EntityRole: return entityAt(index);
        default: return {};
    }
}

void SceneTreeModel::setFindings(std::map<std::string, QString> byBody) {
    if (byBody == findings_) return;
    findings_ = std::move(byBody);
    // Every row may have changed colour or tooltip: the groups' rows and their children.
    const QList<int> roles{Qt::ForegroundRole, Qt::ToolTipRole};
    for (int group = 0; group < GroupCount; ++group) {
        const QModelIndex top = index(group, 0);
        emit dataChanged(top, index(group, columnCount() - 1), roles);
        const int n = rowCount(top);
        if (n > 0) emit dataChanged(index(0, 0, top), index(n - 1, columnCount() - 1, top), roles);
    }
}

QString SceneTreeModel::findingsOf(const std::string& id) const {
    const auto f = findings_.find(id);
    return f == findings_.end() ? QString() : f->second;
}

bool SceneTreeModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || index.column() != 0 || !document_) return false;
    const QString entity = entityAt(index);
    QString why;
    if (document_->renameEntity(entity, value.toString().trimmed(), &why)) return true;
    if (!why.isEmpty()) emit renameRefused(why);
    return false;
}

Qt::ItemFlags SceneTreeModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled;
    const bool entity = !entityAt(index).isEmpty();
    if (entity) f |= Qt::ItemIsSelectable;
    if (entity && index.internalId() != kTop && index.column() == 0) f |= Qt::ItemIsEditable;
    if (index.internalId() != kTop) f |= Qt::ItemNeverHasChildren;
    return f;
}

QVariant SceneTreeModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    return section == 0 ? tr("Name") : tr("Kind");
}

}  // namespace hbf::gui
