#include "SceneEditCommand.h"

#include "SceneDocument.h"

namespace hbf::gui {

SceneEditCommand::SceneEditCommand(SceneDocument* document, const QString& text,
                                   scene::Scene before, scene::Scene after,
                                   QString selectionBefore, QString selectionAfter,
                                   QString mergeKey)
    : QUndoCommand(text),
      document_(document),
      before_(std::move(before)),
      after_(std::move(after)),
      selectionBefore_(std::move(selectionBefore)),
      selectionAfter_(std::move(selectionAfter)),
      mergeKey_(std::move(mergeKey)) {}

void SceneEditCommand::undo() { document_->replaceScene(before_, selectionBefore_); }

void SceneEditCommand::redo() { document_->replaceScene(after_, selectionAfter_); }

bool SceneEditCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = dynamic_cast<const SceneEditCommand*>(other);
    if (!next || next->mergeKey_ != mergeKey_ || next->document_ != document_) return false;
    after_ = next->after_;
    selectionAfter_ = next->selectionAfter_;
    return true;
}

}  // namespace hbf::gui
