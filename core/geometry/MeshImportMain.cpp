// hbf-mesh-import: reads one mesh file with MeshLoader (assimp) and writes the triangles to
// stdout as a mesh buffer (geometry/MeshBuffer.h). Started by IsolatedMeshImporter, so that a
// reader that crashes, hangs or runs out of memory takes only this process down.
// Exit codes: 0 buffer written, 2 the file was refused (reason on stderr), 3 out of memory,
// 4 any other failure, 64 bad command line.
#include "geometry/MeshBuffer.h"
#include "geometry/MeshLoader.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>
#include <string_view>

#include <sys/resource.h>
#include <unistd.h>

namespace {

bool writeAll(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
}

int usage() {
    std::fputs(
        "usage: hbf-mesh-import [--max-bytes N] [--max-vertices N] [--memory-limit BYTES] "
        "[--scale X Y Z] [--raw-units] -- FILE\n",
        stderr);
    return 64;
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

int main(int argc, char** argv) {
    using hbf::geometry::MeshLoadOptions;
    MeshLoadOptions options;
    unsigned long long memoryLimit = 0;
    std::string file;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string_view a = argv[i];
            auto next = [&]() -> const char* {
                if (i + 1 >= argc) throw std::invalid_argument("missing value");
                return argv[++i];
            };
            if (a == "--max-bytes") {
                options.maxFileBytes = std::stoull(next());
            } else if (a == "--max-vertices") {
                options.maxVertices = std::stoull(next());
            } else if (a == "--memory-limit") {
                memoryLimit = std::stoull(next());
            } else if (a == "--scale") {
                for (int k = 0; k < 3; ++k) options.scale[k] = std::stod(next());
            } else if (a == "--raw-units") {
                options.honourFileUnits = false;
            } else if (a == "--" && i + 2 == argc) {
                file = argv[++i];
            } else {
                return usage();
            }
        }
    } catch (const std::exception&) {
        return usage();
    }
    if (file.empty()) return usage();
    // No core file for a crashing reader (it would be the user's mesh, written somewhere), and a
    // bound on memory so a hostile size field fails here rather than in the machine's swap.
    const rlimit noCore{0, 0};
    ::setrlimit(RLIMIT_CORE, &noCore);
    // Not under AddressSanitizer or ThreadSanitizer: their shadow memory already takes terabytes of
    // address space, so any limit makes every later allocation fail (docs/reliability.md).
    if (memoryLimit > 0 && !kSanitized) {
        const rlimit as{memoryLimit, memoryLimit};
        ::setrlimit(RLIMIT_AS, &as);
    }
    try {
        const std::string bytes =
            hbf::geometry::encodeMeshBuffer(hbf::geometry::MeshLoader::load(file, options));
        return writeAll(1, bytes) ? 0 : 4;
    } catch (const hbf::geometry::MeshError& e) {
        writeAll(2, e.reason());
        return 2;
    } catch (const std::bad_alloc&) {
        writeAll(2, "out of memory reading the file (the importer's limit is " +
                        std::to_string(memoryLimit >> 20) + " MB)");
        return 3;
    } catch (const std::exception& e) {
        writeAll(2, std::string("the importer failed: ") + e.what());
        return 4;
    }
}
