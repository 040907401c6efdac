#pragma once

#include <QAbstractItemModel>
#include <QPointer>

#include <map>
#include <string>

namespace hbf::gui {

class SceneDocument;

// The Scene dock's tree: Robot, then Fixtures, Regions and Objects groups with one row per
// entity (columns: name, kind). Names are editable (an undoable rename). Rebuilt when the
// document's structure changes, repainted when only properties change.
class SceneTreeModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Group { RobotRow = 0, FixturesRow = 1, RegionsRow = 2, ObjectsRow = 3, GroupCount = 4 };
    static constexpr int EntityRole = Qt::UserRole + 1;

    explicit SceneTreeModel(QObject* parent = nullptr);

    void setDocument(SceneDocument* document);
    SceneDocument* document() const { return document_; }

    // The row of an entity ("object/red", "robot", ...), invalid when it has none.
    QModelIndex indexOf(const QString& entity) const;
    // The scene checks' findings by body id ("robot" for the robot): those rows are drawn in the
    // warning colour, with the findings in their tooltips.
    void setFindings(std::map<std::string, QString> byBody);
    QString findingsOf(const std::string& id) const;
    QString entityAt(const QModelIndex& index) const;

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

signals:
    // A rename typed into the tree was refused; `why` says why.
    void renameRefused(const QString& why);

private:
    int childCount(int group) const;
    std::map<std::string, QString> findings_;

    QPointer<SceneDocument> document_;
};

}  // namespace hbf::gui
