// hbf_autosave_helper SCENE: opens SCENE as the window does, makes one edit (moves and turns
// object A, renames B to B_moved), lets Autosave write its copy, prints "autosaved" and waits to be
// killed. ReliabilityGuiTest SIGKILLs it and recovers the edit. Settings and autosaves live where
// XDG_DATA_HOME / XDG_CONFIG_HOME say (the test points them at a temporary folder).
#include "Autosave.h"
#include "EntityId.h"
#include "SceneDocument.h"

#include <QGuiApplication>
#include <QThread>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("hbf"));
    QCoreApplication::setOrganizationName(QStringLiteral("HBF Workbench"));
    if (argc != 2) {
        std::fprintf(stderr, "usage: hbf_autosave_helper SCENE\n");
        return 2;
    }
    using namespace hbf::gui;
    try {
        const QString path = QString::fromLocal8Bit(argv[1]);
        SceneDocument document(SceneDocument::readFile(path), path);
        Autosave autosave;
        autosave.setDocument(&document);
        if (!document.setPose(EntityId::object("A"), Eigen::Vector3d(0.123456789, -0.0625, 0.8),
                              Eigen::Vector3d(0, 0, 0.3))) {
            std::fprintf(stderr, "setPose refused\n");
            return 3;
        }
        if (!document.renameEntity(EntityId::object("B"), QStringLiteral("B_moved"))) {
            std::fprintf(stderr, "renameEntity refused\n");
            return 3;
        }
        autosave.saveNow();
        std::printf("autosaved %s\n", qPrintable(autosave.currentFile()));
        std::fflush(stdout);
        for (;;) QThread::sleep(1);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hbf_autosave_helper: %s\n", e.what());
        return 3;
    }
}
