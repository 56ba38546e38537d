// The sample's hair and scarf in the mass-spring model (issue 16): one frame at 30 fps (three
// substeps) while the head shakes — the 1,200 strands with the static partition the description
// gives (each strand's first two fifths carried by the head) and with only the roots static
// (everything else dynamic); the scarf with its band and its ends' tops carried, and with only
// the band's upper edge carried — and the same at rest, where the systems sleep. Budget: 1 ms a
// frame for both with the partition.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "bench_support.h"
#include "runtime/model/avatar.h"
#include "runtime/physics/mass_spring.h"

using namespace avatara;

namespace {

void accessoryFrame(benchmark::State& state, const char* part) {
  const bool partition = state.range(0) != 0;
  const bool moving = state.range(1) != 0;
  const model::Avatar& avatar = bench::sampleAvatar();
  const model::DynamicMesh& hair = avatar.findPart(part)->motion.dynamics.front();
  std::vector<bool> isStatic = hair.isStatic;
  if (!partition && std::string(part) == "hair") {
    // Only each strand's root: the first particle of every run the description made static.
    for (std::size_t i = 0; i < isStatic.size(); ++i) isStatic[i] = hair.isStatic[i] && (i == 0 || !hair.isStatic[i - 1]);
  } else if (!partition) {
    // Only the scarf's highest static particles: the band's upper edge.
    float top = -INFINITY;
    for (std::size_t i = 0; i < isStatic.size(); ++i)
      if (hair.isStatic[i]) top = std::max(top, hair.particles[i].y);
    for (std::size_t i = 0; i < isStatic.size(); ++i) isStatic[i] = hair.isStatic[i] && hair.particles[i].y > top - 0.005f;
  }
  physics::MassSpring system(hair.particles, isStatic, hair.springs, hair.parameters);
  // The head as a ball and the neck as a capsule where the sample's are, and for the scarf the
  // chest.
  std::vector<physics::Capsule> colliders{{{0, 1.56f, 0.01f}, {0, 1.62f, 0.0f}, 0.085f}, {{0, 1.40f, -0.01f}, {0, 1.50f, 0.0f}, 0.055f}};
  if (std::string(part) == "scarf") colliders.push_back({{0, 1.05f, 0.0f}, {0, 1.30f, 0.0f}, 0.11f});
  std::vector<glm::vec3> targets(hair.particles.size());
  int frame = 0;
  std::size_t dynamic = 0;
  for (bool s : isStatic) dynamic += !s;
  for (auto _ : state) {
    // A shake: 20° either way about the neck, 2.5 times a second.
    const float angle = moving ? 0.35f * std::sin(float(frame) / 30.0f * 2.0f * 3.14159f * 2.5f) : 0.0f;
    const glm::mat4 turn = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1.45f, 0)) * glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 1, 0)) *
                           glm::translate(glm::mat4(1.0f), glm::vec3(0, -1.45f, 0));
    for (std::size_t i = 0; i < targets.size(); ++i) targets[i] = glm::vec3(turn * glm::vec4(hair.particles[i], 1.0f));
    system.setTargets(targets);
    system.step(1.0 / 30.0, colliders);
    benchmark::DoNotOptimize(system.positions().data());
    ++frame;
  }
  state.counters["particles"] = double(hair.particles.size());
  state.counters["dynamic"] = double(dynamic);
  state.counters["springs"] = double(hair.springs.size());
  state.counters["asleep"] = system.asleep() ? 1 : 0;
  state.counters["budget_us"] = 1000;
}
void BM_HairFrame(benchmark::State& state) { accessoryFrame(state, "hair"); }
void BM_ScarfFrame(benchmark::State& state) { accessoryFrame(state, "scarf"); }
BENCHMARK(BM_HairFrame)->ArgNames({"partition", "moving"})->Args({1, 1})->Args({0, 1})->Args({1, 0})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScarfFrame)->ArgNames({"partition", "moving"})->Args({1, 1})->Args({0, 1})->Args({1, 0})->Unit(benchmark::kMicrosecond);

}  // namespace
