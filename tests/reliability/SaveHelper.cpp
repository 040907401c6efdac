// hbf_save_helper TARGET FIRST: saves generation FIRST, FIRST+1, ... of saveContent() to TARGET
// through io::writeFileAtomically, forever (until killed). Used by CrashSafeSaveTest, which
// SIGKILLs it at random instants. Exit 3 when a save fails.
#include "SaveContent.h"
#include "io/FileIo.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: hbf_save_helper TARGET FIRST\n");
        return 2;
    }
    const std::string target = argv[1];
    std::uint64_t generation = std::strtoull(argv[2], nullptr, 10);
    try {
        for (;; ++generation) {
            hbf::io::writeFileAtomically(target, hbf::reliability::saveContent(generation));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hbf_save_helper: %s\n", e.what());
        return 3;
    }
}
