#pragma once

#include <QString>

#include <string>

namespace hbf::gui {

// What the 3D view, the Scene tree and the Properties editor call a thing in the scene. Scene ids
// share one namespace (the loader refuses duplicates), but they are prefixed by kind anyway so
// that the robot and goal entries (which have no scene id) fit the same string:
// "robot", "fixture/<id>", "region/<id>", "object/<id>", "goal/<index>".
struct EntityId {
    enum class Kind { None, Robot, Fixture, Region, Object, Goal };

    Kind kind = Kind::None;
    std::string id;  // the scene id; the index for goals
    int goalIndex = -1;

    static EntityId parse(const QString& text);
    static QString robot() { return QStringLiteral("robot"); }
    static QString fixture(const std::string& id) { return make(QStringLiteral("fixture"), id); }
    static QString region(const std::string& id) { return make(QStringLiteral("region"), id); }
    static QString object(const std::string& id) { return make(QStringLiteral("object"), id); }
    static QString goal(int index) { return QStringLiteral("goal/%1").arg(index); }

    bool valid() const { return kind != Kind::None; }

private:
    static QString make(const QString& prefix, const std::string& id) {
        return prefix + QLatin1Char('/') + QString::fromStdString(id);
    }
};

inline EntityId EntityId::parse(const QString& text) {
    EntityId e;
    if (text == robot()) {
        e.kind = Kind::Robot;
        return e;
    }
    const qsizetype slash = text.indexOf(QLatin1Char('/'));
    if (slash <= 0 || slash + 1 >= text.size()) return e;
    const QString prefix = text.left(slash);
    const QString rest = text.mid(slash + 1);
    if (prefix == QLatin1String("fixture")) e.kind = Kind::Fixture;
    else if (prefix == QLatin1String("region")) e.kind = Kind::Region;
    else if (prefix == QLatin1String("object")) e.kind = Kind::Object;
    else if (prefix == QLatin1String("goal")) {
        bool ok = false;
        e.goalIndex = rest.toInt(&ok);
        if (ok && e.goalIndex >= 0) e.kind = Kind::Goal;
        return e;
    }
    e.id = rest.toStdString();
    return e;
}

}  // namespace hbf::gui
