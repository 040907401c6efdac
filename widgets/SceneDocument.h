#pragma once

#include "geometry/Shape.h"
#include "scene/Scene.h"
#include "scene/SceneLoader.h"

#include <Eigen/Core>

#include <QObject>
#include <QString>
#include <QUndoStack>

namespace hbf::gui {

// The open scene (Tiled's Document): owns the scene model and its undo stack. Every edit goes
// through one of the edit functions below, each pushing one SceneEditCommand, so everything a
// user changes can be undone; views observe sceneChanged / structureChanged / selectionChanged.
// Entities are named by EntityId strings ("object/red", "robot", ...). Lives on the GUI thread.
class SceneDocument : public QObject {
    Q_OBJECT
  public:
    explicit SceneDocument(scene::Scene scene, const QString& filePath = {},
                           QObject* parent = nullptr);
    ~SceneDocument() override;

    // Reads a scene file with meshes imported and robot joint counts checked. Thread-safe (the
    // window loads in the background). Throws scene::SceneError naming file:line:column: field.
    static scene::Scene readFile(const QString& path);
    static scene::SceneLoadOptions loadOptions();
    // A new scene: the gripper robot beside a 1.2 m x 0.8 m table whose top is at 0.74 m.
    static scene::Scene defaultScene();

    const scene::Scene& scene() const { return scene_; }
    QString filePath() const { return filePath_; }
    QString displayName() const;
    QUndoStack* undoStack() { return &undo_; }
    bool isModified() const { return !undo_.isClean() || recovered_; }
    // A document recovered from an autosave is modified until saved, even with an empty history.
    void markRecovered();

    // Writes the scene atomically (core's saver) and marks the document clean. Throws
    // scene::SceneError on failure, leaving any old file intact.
    void save(const QString& path);

    QString selection() const { return selection_; }
    void setSelection(const QString& entity);
    bool hasEntity(const QString& entity) const;
    // Every selectable entity: robot, fixtures, regions, objects, in that order.
    QStringList entities() const;

    // Edits. Each returns false (and pushes nothing) when the entity is unknown, the edit is not
    // allowed for its kind, or nothing would change.
    QString addObject(geometry::ShapeKind kind);  // the new entity, selected; "" for meshes
    // Also removes the regions lying on a removed fixture; goals naming what is gone stay, flagged
    // (goalIssue).
    bool removeEntity(const QString& entity);
    QString duplicateEntity(const QString& entity);
    // `error` receives why a name was refused (invalid or already used).
    bool renameEntity(const QString& entity, const QString& newId, QString* error = nullptr);
    // Position and roll-pitch-yaw (radians) of a fixture, an object or the robot base.
    // `merge`: consecutive edits of one pose merge into one undo step (typing into the Properties
    // fields); a 3D drag passes false so that each drag is its own step.
    bool setPose(const QString& entity, const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy,
                 bool merge = true);
    // Where a drag may put object `entity` (an "object/<id>"), given the pose the mouse asks for:
    // the pose moved horizontally just enough that the object's footprint stays on the surface it
    // rests on now (a fixture's or another object's top whose height is the object's bottom and
    // that holds its centre; bounds in the surface's own frame). Unchanged when it rests on
    // nothing (the floor has no edge); centred on the surface when it is wider than it.
    Eigen::Isometry3d clampToSupport(const QString& entity, const Eigen::Isometry3d& pose) const;
    bool setColor(const QString& entity, const scene::Color& color);
    bool setShape(const QString& entity, const scene::ShapeSpec& shape);
    bool setRegionBounds(const QString& entity, const Eigen::Vector3d& min,
                         const Eigen::Vector3d& max);

    // Goals (the Goals dock). addGoal refuses, with the reason in `error`, what the loader would
    // refuse: unknown references, a repeated goal, two goals for the one hand, cleaned / cooked
    // without a sink / stove, robot_at_home without robot.home, holding for the pusher.
    bool addGoal(const scene::GoalConstraint& goal, QString* error = nullptr);
    bool removeGoal(int index);
    // Why goal `index` cannot be planned for (its object, region or base was deleted), "" when it
    // can. Deleting an entity keeps the goals that name it, flagged, so the user decides.
    QString goalIssue(int index) const;
    // The first goal issue as one sentence naming the goal ("" when none): what the planner
    // panel and the save refusal say.
    QString goalIssues() const;
    // "A in region target", "A on B", "holding A", "robot at home", "A cleaned", ...
    static QString describeGoal(const scene::GoalConstraint& goal);

    // The roll-pitch-yaw of any pose, R = Rz(yaw) Ry(pitch) Rx(roll) (the scene format's).
    static Eigen::Vector3d rpyOf(const geometry::Pose& pose);
    // Whether a name is a valid scene id (as the loader checks it).
    static bool isValidId(const QString& id);

    // Used by SceneEditCommand only: installs a scene and a selection, emitting the signals.
    void replaceScene(const scene::Scene& scene, const QString& selection);

  signals:
    void sceneChanged();
    // Entities were added, removed or renamed (the tree must be rebuilt).
    void structureChanged();
    void selectionChanged(const QString& entity);
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

  private:
    template <typename Change>
    bool edit(const QString& text, Change&& change, const QString& selectionAfter,
              const QString& mergeKey = {});
    QString uniqueId(const std::string& stem) const;

    scene::Scene scene_;
    QString filePath_;
    QString selection_;
    QUndoStack undo_;
    bool recovered_ = false;
};

}  // namespace hbf::gui
