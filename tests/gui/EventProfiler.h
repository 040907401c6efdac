#pragma once

// A QApplication that times every top-level event delivery on the GUI thread (receiver, event
// type, milliseconds) while profiling is on, so a responsiveness test can say which handlers made
// a long event-loop tick, not only that one happened. Nested deliveries (sendEvent inside a
// handler) count towards the outer one.

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QMetaEnum>
#include <QString>
#include <QThread>

#include <algorithm>
#include <vector>

namespace hbf::gui::test {

class ProfilingApplication : public QApplication {
  public:
    struct Delivery {
        QString what;  // receiver class (objectName) <- parent class, and the event type
        double ms = 0;
    };

    ProfilingApplication(int& argc, char** argv) : QApplication(argc, argv) {}

    void startProfiling() {
        deliveries_.clear();
        profiling_ = true;
    }
    void stopProfiling() { profiling_ = false; }
    // The slowest deliveries since startProfiling(), slowest first.
    std::vector<Delivery> slowest(std::size_t n) const {
        std::vector<Delivery> all = deliveries_;
        std::sort(all.begin(), all.end(),
                  [](const Delivery& a, const Delivery& b) { return a.ms > b.ms; });
        if (all.size() > n) all.resize(n);
        return all;
    }
    static ProfilingApplication* instance() {
        return dynamic_cast<ProfilingApplication*>(QCoreApplication::instance());
    }

    bool notify(QObject* receiver, QEvent* event) override {
        if (!profiling_ || depth_ > 0 || QThread::currentThread() != thread())
            return QApplication::notify(receiver, event);
        ++depth_;
        QElapsedTimer clock;
        clock.start();
        // Described before delivery: the receiver may be gone after it (DeferredDelete).
        const char* cls = receiver->metaObject()->className();
        const char* parent =
            receiver->parent() ? receiver->parent()->metaObject()->className() : nullptr;
        const QString name = receiver->objectName();
        const QEvent::Type type = event->type();
        const bool result = QApplication::notify(receiver, event);
        const double ms = double(clock.nsecsElapsed()) / 1e6;
        --depth_;
        if (ms >= 2.0) deliveries_.push_back({describe(cls, name, parent, type), ms});
        return result;
    }

  private:
    static QString describe(const char* cls, const QString& name, const char* parent,
                            QEvent::Type type) {
        QString text = QString::fromLatin1(cls);
        if (!name.isEmpty()) text += QLatin1Char('(') + name + QLatin1Char(')');
        if (parent) text += QStringLiteral(" <- ") + QString::fromLatin1(parent);
        const char* key = QMetaEnum::fromType<QEvent::Type>().valueToKey(type);
        text += QLatin1Char(' ') + (key ? QString::fromLatin1(key) : QString::number(int(type)));
        return text;
    }

    bool profiling_ = false;
    int depth_ = 0;
    std::vector<Delivery> deliveries_;
};

}  // namespace hbf::gui::test
