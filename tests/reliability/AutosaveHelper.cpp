// hbf_autosave_helper SCENE [--loop]: opens SCENE as the window does, makes one edit (moves and
// turns object A, renames B to B_moved), lets Autosave write its copy, prints "autosaved" and waits
// to be killed. ReliabilityGuiTest SIGKILLs it and recovers the edit.
// With --loop it prints "ready" after the rename, then reads commands from stdin, one a line:
//   kill MICROSECONDS  forks a saver child that autosaves generation after generation (generation
//                      j puts A at generationPosition(j)), SIGKILLs it that long after the fork and
//                      prints "killed J": J saves had returned before the kill;
//   time N             the same, but kills the child once N saves have returned and prints
//                      "timed NANOSECONDS" (the pace of the sequence, for choosing instants).
// Forking from the loaded document makes a kill cost milliseconds instead of a process start, so
// the test can afford many; the child is a plain process (no threads were started), and SIGKILL
// of it is what the issue asks about.
// Settings and autosaves live where XDG_DATA_HOME / XDG_CONFIG_HOME say (the test points them at a
// temporary folder).
#include "AutosaveHelper.h"
#include "Autosave.h"
#include "EntityId.h"
#include "SceneDocument.h"

#include <QCoreApplication>
#include <QThread>

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <string>
#include <thread>

#include <cstdio>
#include <cstring>
#include <exception>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("hbf"));
    QCoreApplication::setOrganizationName(QStringLiteral("HBF Workbench"));
    const bool loop = argc == 3 && std::strcmp(argv[2], "--loop") == 0;
    if (argc != 2 && !loop) {
        std::fprintf(stderr, "usage: hbf_autosave_helper SCENE [--loop]\n");
        return 2;
    }
    using namespace hbf::gui;
    try {
        const QString path = QString::fromLocal8Bit(argv[1]);
        SceneDocument document(SceneDocument::readFile(path), path);
        Autosave autosave;
        autosave.setDocument(&document);
        if (!document.renameEntity(EntityId::object("B"), QStringLiteral("B_moved"))) {
            std::fprintf(stderr, "renameEntity refused\n");
            return 3;
        }
        if (loop) {
            // Saves returned so far by the current child, shared with this parent.
            auto* completed = static_cast<std::atomic<int>*>(
                mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE,
                     MAP_SHARED | MAP_ANONYMOUS, -1, 0));
            if (completed == MAP_FAILED) return 3;
            std::printf("ready\n");
            std::fflush(stdout);
            std::string command;
            long long argument = 0;
            while (std::cin >> command >> argument) {
                completed->store(0);
                const auto start = std::chrono::steady_clock::now();
                const pid_t child = fork();
                if (child < 0) return 3;
                if (child == 0) {
                    for (int j = 1;; ++j) {
                        if (!document.setPose(EntityId::object("A"),
                                              hbf::test::generationPosition(j),
                                              Eigen::Vector3d(0, 0, 0.3))) {
                            _exit(3);
                        }
                        autosave.saveNow();
                        completed->store(j);
                    }
                }
                if (command == "time") {
                    while (completed->load() < argument) {
                        std::this_thread::sleep_for(std::chrono::microseconds(50));
                    }
                } else {
                    std::this_thread::sleep_for(std::chrono::microseconds(argument));
                }
                kill(child, SIGKILL);
                const auto elapsed = std::chrono::steady_clock::now() - start;
                int status = 0;
                waitpid(child, &status, 0);
                if (!WIFSIGNALED(status)) return 3;
                if (command == "time") {
                    std::printf("timed %lld\n",
                                static_cast<long long>(std::chrono::nanoseconds(elapsed).count()));
                } else {
                    std::printf("killed %d\n", completed->load());
                }
                std::fflush(stdout);
            }
            return 0;
        }
        if (!document.setPose(EntityId::object("A"), Eigen::Vector3d(0.123456789, -0.0625, 0.8),
                              Eigen::Vector3d(0, 0, 0.3))) {
            std::fprintf(stderr, "setPose refused\n");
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
