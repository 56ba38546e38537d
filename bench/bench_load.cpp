// Loading the sample avatar: XML description, assimp import of human.zae (13,380 + 1,064
// vertices), welding, normals, region selection and landmark snapping.
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "package/package.h"

static void BM_LoadSampleAvatar(benchmark::State& state) {
  for (auto _ : state) {
    auto avatar = avatara::bench::loadSample();
    if (!avatar) {
      state.SkipWithError(avatar.error().message.c_str());
      break;
    }
    benchmark::DoNotOptimize(avatar->vertexCount());
  }
}
BENCHMARK(BM_LoadSampleAvatar)->Unit(benchmark::kMillisecond);

// The same avatar from its .avatara package: the SQLite file read and checked (every content's
// hash), mounted, and the description loaded from it — the meshes in Avatara's own form, so no
// Collada is parsed. Compare with BM_LoadSampleAvatar.
static void BM_LoadSamplePackage(benchmark::State& state) {
  static const avatara::bench::ScratchFolder folder("avatara-bench-package");
  const std::filesystem::path file = folder.path / "sample.avatara";
  const avatara::plugins::AssimpImporter importer;
  if (!std::filesystem::exists(file))
    if (auto written = avatara::package::writePackage(avatara::bench::sampleAvatarPath(), file, importer,
                                                      avatara::DataSearchPath::fromEnvironment());
        !written) {
      state.SkipWithError(written.error().message.c_str());
      return;
    }
  for (auto _ : state) {
    auto avatar = avatara::package::loadAvatar(file, importer, avatara::DataSearchPath::fromEnvironment());
    if (!avatar) {
      state.SkipWithError(avatar.error().message.c_str());
      break;
    }
    benchmark::DoNotOptimize(avatar->vertexCount());
  }
  state.counters["MB"] = double(std::filesystem::file_size(file)) / 1e6;
}
BENCHMARK(BM_LoadSamplePackage)->Unit(benchmark::kMillisecond);

// Packing the sample (its meshes imported and converted, every file hashed and stored).
static void BM_WriteSamplePackage(benchmark::State& state) {
  static const avatara::bench::ScratchFolder folder("avatara-bench-package-write");
  const avatara::plugins::AssimpImporter importer;
  for (auto _ : state) {
    auto written = avatara::package::writePackage(avatara::bench::sampleAvatarPath(), folder.path / "sample.avatara", importer,
                                                  avatara::DataSearchPath::fromEnvironment());
    if (!written) {
      state.SkipWithError(written.error().message.c_str());
      break;
    }
  }
}
BENCHMARK(BM_WriteSamplePackage)->Unit(benchmark::kMillisecond);
