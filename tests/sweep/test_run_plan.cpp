// The sweep plan: order, grid, seeds, families, recorded paths, generated files, shards.
#include <gtest/gtest.h>

#include <set>

#include "sim/worldgen/generator.hpp"
#include "tests/sweep/sweep_test_util.hpp"
#include "tools/os/atomic_file.hpp"
#include "tools/sweep/run_plan.hpp"

namespace bipednav::sweep {
namespace {

constexpr const char* kRoom = R"(name: NAME
seed: 9
duration: 30
world: {walls: [[0, 0], [6, 4]]}
robot: {start: [1, 1, 0]}
goals: [{pose: [5, 3, 0]}]
)";

std::string Room(const std::string& name) {
  std::string text = kRoom;
  text.replace(text.find("NAME"), 4, name);
  return text;
}

SweepManifest Manifest(const std::filesystem::path& dir) {
  SweepManifest m;
  m.name = "plan";
  m.folder = dir;
  m.file = dir / "m.yaml";
  ScenarioSource paper;
  paper.glob.pattern = "paper/*.yaml";
  ScenarioSource generated;
  generated.generated = true;
  generated.generate = GenerateSource{sim::WorldFamily::kRooms, 2, 5, {0, 40}};
  ScenarioSource named;
  named.glob = GlobSource{(dir / "extra" / "*.yaml").string(), "mine"};
  m.scenarios = {paper, generated, named};
  m.parameters = {ParameterAxis{"nav.max_vel_x", {0.4, 0.6}}, ParameterAxis{"nav.inflation_radius", {0.5, 0.6, 0.7}}};
  return m;
}

struct RunPlanFixture {
  std::filesystem::path dir = FreshDir();
  RunPlanFixture() {
    WriteText(dir / "paper" / "b_room.yaml", Room("b_room"));
    WriteText(dir / "paper" / "a_room.yaml", Room("a_room"));
    WriteText(dir / "extra" / "c_room.yaml", Room("c_room"));
  }
};

TEST(RunPlan, OrderGridSeedsAndFamilies) {
  RunPlanFixture f;
  const std::filesystem::path out = f.dir / "out";
  auto plan = PlanSweep(Manifest(f.dir), out);
  ASSERT_TRUE(plan) << plan.error();
  ASSERT_EQ(plan->scenarios.size(), 2u + 4u + 1u);
  EXPECT_EQ(plan->scenarios[0].scenario.name, "a_room");  // a glob's files sorted
  EXPECT_EQ(plan->scenarios[0].family, "paper");          // the folder's name
  EXPECT_FALSE(plan->scenarios[0].difficulty_pct);
  EXPECT_EQ(plan->scenarios[0].recorded_file, (f.dir / "paper" / "a_room.yaml").string());  // outside OUT: absolute
  EXPECT_EQ(plan->scenarios[2].scenario.name, "rooms_d000_s5_000");
  EXPECT_EQ(plan->scenarios[2].recorded_file, "scenarios/rooms/rooms_d000_s5_000.yaml");  // inside OUT: relative
  EXPECT_EQ(plan->scenarios[4].scenario.name, "rooms_d040_s5_000");
  EXPECT_EQ(*plan->scenarios[4].difficulty_pct, 40);
  EXPECT_EQ(plan->scenarios[6].family, "mine");
  // 2 x 3 parameter sets, the last key fastest; keys sorted inside each set.
  ASSERT_EQ(plan->parameter_sets.size(), 6u);
  EXPECT_EQ(plan->parameter_sets[0].values.dump(), R"({"nav.inflation_radius":0.5,"nav.max_vel_x":0.4})");
  EXPECT_EQ(plan->parameter_sets[1].values.dump(), R"({"nav.inflation_radius":0.6,"nav.max_vel_x":0.4})");
  EXPECT_EQ(plan->parameter_sets[3].values.dump(), R"({"nav.inflation_radius":0.5,"nav.max_vel_x":0.6})");
  // Without seeds every scenario runs once with its own seed.
  ASSERT_EQ(plan->runs.size(), 7u * 6u);
  EXPECT_EQ(plan->runs[0].seed, 9u);
  EXPECT_EQ(plan->runs[6 * 2].seed, 5u);  // a generated world's own seed is the generator's
  for (std::size_t i = 0; i < plan->runs.size(); ++i) EXPECT_EQ(plan->runs[i].index, i);
  EXPECT_EQ(plan->runs[1].id, "a_room-s9-p" + plan->parameter_sets[1].hash.substr(0, 8));
  std::set<std::string> ids;
  for (const PlannedRun& r : plan->runs) ids.insert(r.id);
  EXPECT_EQ(ids.size(), plan->runs.size());
}

TEST(RunPlan, SeedsOverrideAndGeneratedFilesAreTheGeneratorsBytes) {
  RunPlanFixture f;
  SweepManifest m = Manifest(f.dir);
  m.seeds = {1, 2};
  m.parameters.clear();
  const std::filesystem::path out = f.dir / "out";
  auto plan = PlanSweep(m, out);
  ASSERT_TRUE(plan) << plan.error();
  ASSERT_EQ(plan->runs.size(), 7u * 2u);
  EXPECT_EQ(plan->runs[0].seed, 1u);
  EXPECT_EQ(plan->runs[1].seed, 2u);
  EXPECT_EQ(plan->parameter_sets[0].hash, "08f44b07b5901a25");  // FNV-1a 64 of "{}"
  auto world = sim::GenerateWorld(sim::GenerateRequest{sim::WorldFamily::kRooms, 40, 5, 1});
  ASSERT_TRUE(world);
  EXPECT_EQ(*os::ReadFile((out / "scenarios/rooms/rooms_d040_s5_001.yaml").string()), world->yaml);
  // Planning again (another shard, a resume) leaves the files as they are.
  const auto before = std::filesystem::last_write_time(out / "scenarios/rooms/rooms_d040_s5_001.yaml");
  ASSERT_TRUE(PlanSweep(m, out));
  EXPECT_EQ(std::filesystem::last_write_time(out / "scenarios/rooms/rooms_d040_s5_001.yaml"), before);
}

TEST(RunPlan, InvalidFilesAndRepeatedNamesAreErrors) {
  RunPlanFixture f;
  WriteText(f.dir / "extra" / "d_room.yaml", Room("a_room"));       // a second a_room
  WriteText(f.dir / "extra" / "e_broken.yaml", "name: e\nduration: -1\n");
  auto plan = PlanSweep(Manifest(f.dir), f.dir / "out");
  ASSERT_FALSE(plan);
  EXPECT_NE(plan.error().find("two scenario files are named 'a_room'"), std::string::npos) << plan.error();
  EXPECT_NE(plan.error().find("e_broken.yaml"), std::string::npos) << plan.error();
}

TEST(RunPlan, ShardsPartitionThePlan) {
  std::vector<PlannedRun> runs(23);
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i].index = i;
  for (int n : {1, 2, 4, 7, 23, 30}) {
    std::multiset<std::size_t> seen;
    for (int i = 1; i <= n; ++i) {
      for (const PlannedRun& r : ShardRuns(runs, i, n)) {
        seen.insert(r.index);
        EXPECT_EQ(static_cast<int>(r.index % n), i - 1);
      }
    }
    EXPECT_EQ(seen.size(), runs.size()) << n << " shards";
    for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(seen.count(i), 1u);
  }
  EXPECT_EQ(*ParseShard("3/8"), std::make_pair(3, 8));
  for (const char* bad : {"0/4", "5/4", "1/0", "2", "a/b", "1/2/3", "-1/2"}) EXPECT_FALSE(ParseShard(bad)) << bad;
}

}  // namespace
}  // namespace bipednav::sweep
