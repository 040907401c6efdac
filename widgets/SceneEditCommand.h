#pragma once

#include "scene/Scene.h"

#include <QString>
#include <QUndoCommand>

namespace hbf::gui {

class SceneDocument;

// One undoable edit of a SceneDocument, kept as the scene before and after it (and the selection
// before and after). Scenes are small — tens of bodies, meshes shared by pointer — so a snapshot
// costs a few kilobytes and gives every kind of edit (add, delete, duplicate, rename, move,
// recolour, resize) the same exact undo, including the goal references a rename rewrites.
// Consecutive edits of the same property of the same entity (spin-box typing) merge into one step.
class SceneEditCommand : public QUndoCommand {
public:
    // `mergeKey` empty: never merges. Otherwise merges with a following command of the same key.
    SceneEditCommand(SceneDocument* document, const QString& text, scene::Scene before,
                     scene::Scene after, QString selectionBefore, QString selectionAfter,
                     QString mergeKey = {});

    void undo() override;
    void redo() override;
    int id() const override { return mergeKey_.isEmpty() ? -1 : 1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    SceneDocument* document_;
    scene::Scene before_;
    scene::Scene after_;
    QString selectionBefore_;
    QString selectionAfter_;
    QString mergeKey_;
};

}  // namespace hbf::gui
