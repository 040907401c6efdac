// Replays, through the fuzz targets' entry points, every seed (the shipped scenes, the test scenes
// valid and invalid, the mesh seeds), the minimised corpus kept from the fuzz runs, and every
// input that once crashed (regressions/): a fast check in every build that what was fixed stays
// fixed, without clang or libFuzzer.
#include "FuzzTargets.h"

#include "geometry/MeshBuffer.h"
#include "geometry/MeshLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace hbf::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesUnder(const fs::path& dir, const std::string& extension = {}) {
    std::vector<fs::path> out;
    if (!fs::is_directory(dir)) return out;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        if (!extension.empty() && entry.path().extension() != extension) continue;
        out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string bytesOf(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path kFuzzDir = HBF_FUZZ_DIR;
const fs::path kSource = HBF_SOURCE_DIR;
const fs::path kSceneDir = fs::path(HBF_TEST_DATA_DIR) / "scenes" / "valid";

template <typename Feed>
std::size_t replay(const std::vector<fs::path>& files, Feed feed) {
    for (const fs::path& file : files) {
        const std::string bytes = bytesOf(file);
        try {
            feed(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        } catch (const std::exception& e) {
            ADD_FAILURE() << file << ": " << e.what();
        }
    }
    return files.size();
}

TEST(FuzzCorpusReplay, SceneSeedsCorpusAndCrashInputs) {
    std::vector<fs::path> files = filesUnder(kSource / "scenes", ".json");
    for (const auto& dir : {fs::path(HBF_TEST_DATA_DIR) / "scenes", kFuzzDir / "corpus" / "scene",
                            kFuzzDir / "regressions" / "scene"}) {
        const auto more = filesUnder(dir, dir.filename() == "scenes" ? ".json" : "");
        files.insert(files.end(), more.begin(), more.end());
    }
    const std::size_t n = replay(files, [](const std::uint8_t* d, std::size_t s) {
        fuzzSceneText(d, s, kSceneDir);
    });
    EXPECT_GT(n, 70u);  // the shipped scenes and the invalid corpus at least
}

TEST(FuzzCorpusReplay, MeshSeedsCorpusAndCrashInputs) {
    std::vector<fs::path> files;
    for (const auto& dir : {kFuzzDir / "seeds" / "mesh", kFuzzDir / "corpus" / "mesh",
                            kFuzzDir / "regressions" / "mesh"}) {
        const auto more = filesUnder(dir);
        files.insert(files.end(), more.begin(), more.end());
    }
    const std::size_t n = replay(files, fuzzMeshImport);
    EXPECT_GE(n, 13u);
}

// Every mesh seed is a valid mesh of its format, so the seeds exercise each reader's success path.
TEST(FuzzCorpusReplay, EveryMeshFormatHasAValidSeed) {
    std::vector<int> modes;
    const fs::path scratch = fs::temp_directory_path() / "hbf_fuzz_seed_check";
    fs::create_directories(scratch);
    for (const fs::path& f : filesUnder(kFuzzDir / "seeds" / "mesh")) {
        const std::string bytes = bytesOf(f);
        ASSERT_FALSE(bytes.empty()) << f;
        const int mode = static_cast<unsigned char>(bytes[0]) % kMeshModes;
        modes.push_back(mode);
        const std::string body = bytes.substr(1);
        if (const char* ext = meshModeExtension(mode)) {
            const fs::path file = scratch / (f.stem().string() + ext);
            std::ofstream(file, std::ios::binary) << body;
            EXPECT_NO_THROW(geometry::MeshLoader::load(file)) << f;
        } else {
            EXPECT_NO_THROW(geometry::decodeMeshBuffer(body, f, {})) << f;
        }
    }
    fs::remove_all(scratch);
    for (int m = 0; m < kMeshModes; ++m)
        EXPECT_NE(std::find(modes.begin(), modes.end(), m), modes.end()) << "mode " << m;
}

}  // namespace
}  // namespace hbf::fuzz
