#pragma once

#include <QPointer>
#include <QWidget>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace hbf::gui {

class SceneDocument;

// The Goals dock: the open scene's goal constraints, one row each, and a form to add one — object
// in region, object on object (or fixture), holding object, hand empty, robot at its home
// configuration, cleaned, cooked — from choices filled from the scene. Adding and removing are
// undoable document edits. A goal whose object, region or base was deleted keeps its row with a
// warning icon and a tooltip saying what is missing (the planner refuses the scene until it is
// fixed). Selecting a row selects the goal's marker in the 3D view.
class GoalsPanel : public QWidget {
    Q_OBJECT
public:
    explicit GoalsPanel(QWidget* parent = nullptr);

    void setDocument(SceneDocument* document);

    QListWidget* list() const { return list_; }
    QComboBox* typeChoice() const { return type_; }
    QComboBox* objectChoice() const { return object_; }
    // The region (in region) or the base (on); hidden for the other types.
    QComboBox* targetChoice() const { return target_; }
    QPushButton* addButton() const { return add_; }
    QPushButton* removeButton() const { return remove_; }
    // Why the last add was refused ("" after a successful one).
    QString lastError() const;

public slots:
    void addFromForm();
    void removeSelected();

private:
    void refresh();
    void fillChoices();
    void updateForm();
    void syncSelection(const QString& entity);

    QPointer<SceneDocument> document_;
    QListWidget* list_ = nullptr;
    QComboBox* type_ = nullptr;
    QComboBox* object_ = nullptr;
    QLabel* targetLabel_ = nullptr;
    QComboBox* target_ = nullptr;
    QPushButton* add_ = nullptr;
    QPushButton* remove_ = nullptr;
    QLabel* error_ = nullptr;
    bool syncing_ = false;
};

}  // namespace hbf::gui
