#pragma once

#include "planner/model/PlannerOptions.h"
#include "util/Params.h"

#include <QString>
#include <QStringList>
#include <QWidget>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class QLabel;
class QPushButton;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace hbf::gui {

// The planner's declared parameters (planio::allParams(): search.* and manip.*), shown and set
// from their declaration, as `hbf plan --list-params` and `--set name=value` do: a tree grouped by
// prefix, one row a parameter with its value, unit, range and default, the one-line description as
// its tooltip. A typed value is checked against the declaration; a bad one turns its cell red with
// the reason and is not applied. Values that differ from their default are bold, with a Reset per
// row and a Reset all. The defaults are what the open problem asks for by itself (declared value,
// the domain's preset, the scene's planner.params), so a row is "changed" exactly when it changes
// the run. Locked (read
// only) while a run is active. The section is collapsible ("Parameters"), closed at first.
//
// The values persist in the application settings (group "plannerParameters", only the changed
// ones, by name; docs/decisions/0110-planner-parameters-in-app-settings.md).
class ParamEditor : public QWidget {
    Q_OBJECT
  public:
    enum Column { NameColumn, ValueColumn, UnitColumn, RangeColumn, DefaultColumn, ResetColumn };

    explicit ParamEditor(QWidget* parent = nullptr);

    // The current values: every declared parameter, the edits applied. manip.* go into the
    // problem the run builds (planio::tabletopProblem), search.* into the run's options.
    const ParamSet& params() const { return params_; }
    // The baseline (setBaseline): what "changed" is measured against.
    const ParamSet& defaults() const { return defaults_; }
    // The values the open problem asks for by itself (planio::runParams: declared defaults, the
    // domain's preset, the scene's planner.params) as the defaults; values changed by the user
    // stay as they are, the others follow.
    void setBaseline(ParamSet baseline);
    // The changed values, in declaration order: the caller's settings of the run
    // (planio::tabletopProblem, as `hbf plan --set` gives them).
    std::vector<std::pair<std::string, double>> settings() const;

    // Sets every search.* value into `options` (the baseline's included, so that a scene's
    // planner.params reach the run as its file's do in `hbf plan`).
    void applySearchOptions(planner::PlannerOptions& options) const;
    // The changed values as `--set` arguments ("manip.ik.restarts=20"), in declaration order.
    QStringList setArguments() const;

    // Sets a value from text, as typing it in the Value cell does. Returns the reason it was
    // refused (the row then shows it in red), or nothing when it was applied.
    std::optional<QString> setValue(const std::string& name, const QString& text);
    void reset(const std::string& name);
    void resetAll();
    bool isChanged(const std::string& name) const;
    // The reason the last text typed for a row was refused; empty when the row is fine.
    QString error(const std::string& name) const;

    void setLocked(bool locked);
    bool isLocked() const { return locked_; }
    void setExpanded(bool expanded);
    bool isExpanded() const;

    QTreeWidget* tree() const { return tree_; }
    QTreeWidgetItem* row(const std::string& name) const;
    QToolButton* resetButton(const std::string& name) const;

  signals:
    // A value was applied or reset (the next run plans with it).
    void changed();
    // One line for the log: a stored value that no longer fits the declaration, dropped.
    void message(const QString& text);

  private:
    void buildTree();
    void refreshRow(const std::string& name);
    void refreshAll();
    void onItemChanged(QTreeWidgetItem* item, int column);
    void applied();
    void save() const;
    void restore();

    ParamSet params_;
    ParamSet defaults_;
    std::map<std::string, QTreeWidgetItem*> rows_;
    std::map<std::string, QToolButton*> resets_;
    std::map<std::string, QString> errors_;
    QToolButton* toggle_ = nullptr;
    QWidget* body_ = nullptr;
    QTreeWidget* tree_ = nullptr;
    QLabel* status_ = nullptr;
    QPushButton* resetAll_ = nullptr;
    bool locked_ = false;
};

}  // namespace hbf::gui
