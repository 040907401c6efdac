// libFuzzer target: the scene loader (docs/reliability.md has the commands and the results).
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    hbf::fuzz::fuzzSceneText(data, size, HBF_FUZZ_SCENE_DIR);
    return 0;
}
