// Milliseconds per TEB planning cycle in closed loop on local maps like the paper's scenarios:
// a 4 m × 4 m, 0.05 m local CostGrid rolling with the robot, obstacles extracted from it
// (CostGridObstacleExtractor), the planner warm-started every 0.1 s cycle, the robot moved along
// the selected trajectory. Worlds: paper sim 1 (nine r = 0.15 m cylinders on a 1.5 m grid, the
// straight global path runs through three of them) and hw 1 (two 0.5 × 1.0 m boxes).
// Each configuration reports mean/p50/p99/max of one cycle (extraction + Plan) as counters, plus
// the same from the calling thread's CPU clock (cpu_*: robust on a shared machine; with 2 threads
// the alternatives run beside it, so this is the cycle's critical path) and the process's
// (proc_cpu_mean_ms: all threads), for 1 and 2 optimisation threads (TebConfig::threads), NLopt objective
// evaluations per cycle (evals_p50, evals_p99: the budget actually used), goals reached and
// the mean simulated time to reach them (goal_time_s), collisions (clearance < footprint) and
// infeasible cycles, so speed is read next to what the planner achieved.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <vector>

#include "nav/planning/teb/costgrid_obstacles.hpp"
#include "nav/planning/teb/teb_planner.hpp"

namespace {

using namespace bipednav;
using namespace bipednav::planning;

struct Box { double cx, cy, sx, sy; };
struct World {
  std::vector<TebObstacle> cylinders;
  std::vector<Box> boxes;
  Pose2D start, goal;
};

World CylinderWorld() {
  World w;
  for (int i = 1; i <= 3; ++i) {
    for (int j = 1; j <= 3; ++j) w.cylinders.push_back({{1.5 * i, 1.5 * j}, 0.15, {0, 0}});
  }
  w.start = {0.5, 0.5, M_PI / 4};
  w.goal = {5.5, 5.5, M_PI / 4};
  return w;
}

World BoxWorld() {
  World w;
  w.boxes = {{3.5, 4.1, 0.5, 1.0}, {6.5, 3.8, 1.0, 0.5}};
  w.start = {0.5, 4.0, 0.0};
  w.goal = {9.5, 4.0, 0.0};
  return w;
}

double Clearance(const World& w, double x, double y) {
  double d = 1e9;
  for (const TebObstacle& c : w.cylinders) d = std::min(d, std::hypot(x - c.position.x(), y - c.position.y()) - c.radius);
  for (const Box& b : w.boxes) {
    const double dx = std::max(std::abs(x - b.cx) - 0.5 * b.sx, 0.0);
    const double dy = std::max(std::abs(y - b.cy) - 0.5 * b.sy, 0.0);
    d = std::min(d, std::hypot(dx, dy));
  }
  return d;
}

// Rolling 4 m × 4 m local map at 0.05 m centred on the robot: lethal where an obstacle covers the
// cell centre.
void Rasterise(const World& w, const Pose2D& robot, CostGrid& grid) {
  GridGeometry& g = grid.geometry;
  g.resolution = 0.05;
  g.width = g.height = 80;
  g.origin_x = std::floor((robot.x - 2.0) / g.resolution) * g.resolution;
  g.origin_y = std::floor((robot.y - 2.0) / g.resolution) * g.resolution;
  grid.cells.assign(g.size(), cost::kFree);
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      if (Clearance(w, g.CellCenterX(i), g.CellCenterY(j)) <= 0.0) grid.At(Cell{i, j}) = cost::kLethal;
    }
  }
}

Pose2D Interpolate(const TebTrajectory& t, double time) {
  for (std::size_t k = 0; k + 1 < t.poses.size(); ++k) {
    if (t.poses[k + 1].t >= time) {
      const double u = (time - t.poses[k].t) / std::max(t.poses[k + 1].t - t.poses[k].t, 1e-9);
      const Pose2D& a = t.poses[k].pose;
      const Pose2D& b = t.poses[k + 1].pose;
      return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.yaw + u * AngleDiff(b.yaw, a.yaw)};
    }
  }
  return t.poses.back().pose;
}

// CPU time of this thread, ms: robust against the other processes sharing the machine.
double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min(v.size() - 1.0, std::floor(p * (v.size() - 1) + 0.5)))];
}

double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

void RunClosedLoop(benchmark::State& state, const World& w, bool homotopy) {
  TebConfig c;
  c.enable_homotopy_class_planning = homotopy;
  c.threads = static_cast<int>(state.range(0));
  TebPlanner planner = TebPlanner::Create(c).value();
  const CostGridObstacleExtractor extractor = CostGridObstacleExtractor::Create({}).value();
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i <= 100; ++i) {
    const double u = i / 100.0;
    path.push_back({w.start.x + u * (w.goal.x - w.start.x), w.start.y + u * (w.goal.y - w.start.y)});
  }
  Pose2D robot = w.start;
  Twist2D vel;
  CostGrid grid;
  std::vector<double> ms, cpu_ms, proc_ms, evals;
  double min_clear = 1e9;
  int goals = 0, collisions = 0, infeasible = 0, cycles_in_run = 0, cycles_to_goals = 0;
  for (auto _ : state) {
    Rasterise(w, robot, grid);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuMs();
    const double p0 = ProcessCpuMs();
    TebInputs in;
    in.start = robot;
    in.start_velocity = vel;
    in.global_path = path;
    in.goal = w.goal;
    in.obstacles = extractor.Extract(grid, robot);
    in.local_costmap = &grid;
    const TebPlan plan = planner.Plan(in);
    const double dt_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(dt_ms * 1e-3);
    ms.push_back(dt_ms);
    cpu_ms.push_back(ThreadCpuMs() - c0);
    proc_ms.push_back(ProcessCpuMs() - p0);
    evals.push_back(plan.evaluations);
    ++cycles_in_run;
    const bool done = plan.status == TebStatus::kGoalReached || cycles_in_run > 600;
    if (plan.status == TebStatus::kGoalReached) {
      ++goals;
      cycles_to_goals += cycles_in_run;
    }
    if (plan.status == TebStatus::kNoFeasibleTrajectory) ++infeasible;
    if (plan.status == TebStatus::kOk) {
      robot = Interpolate(*plan.Selected(), 0.1);  // 10 Hz control: follow the band for 0.1 s
      vel = plan.command;
    } else {
      vel = {};
    }
    const double cl = Clearance(w, robot.x, robot.y);
    min_clear = std::min(min_clear, cl);
    if (cl < c.footprint_radius) ++collisions;
    if (done) {
      robot = w.start;
      vel = {};
      planner.Reset();
      cycles_in_run = 0;
    }
  }
  double sum = 0.0, cpu_sum = 0.0, proc_sum = 0.0;
  for (double m : ms) sum += m;
  for (double m : cpu_ms) cpu_sum += m;
  for (double m : proc_ms) proc_sum += m;
  state.counters["mean_ms"] = sum / ms.size();
  state.counters["p50_ms"] = Percentile(ms, 0.5);
  state.counters["p99_ms"] = Percentile(ms, 0.99);
  state.counters["max_ms"] = Percentile(ms, 1.0);
  state.counters["cpu_mean_ms"] = cpu_sum / cpu_ms.size();
  state.counters["cpu_p50_ms"] = Percentile(cpu_ms, 0.5);
  state.counters["cpu_p99_ms"] = Percentile(cpu_ms, 0.99);
  state.counters["proc_cpu_mean_ms"] = proc_sum / proc_ms.size();
  state.counters["evals_p50"] = Percentile(evals, 0.5);
  state.counters["evals_p99"] = Percentile(evals, 0.99);
  state.counters["goals"] = goals;
  state.counters["goal_time_s"] = goals > 0 ? 0.1 * cycles_to_goals / goals : 0.0;  // sim time
  state.counters["collisions"] = collisions;
  state.counters["infeasible"] = infeasible;
  state.counters["min_clear_m"] = min_clear;
}

void BM_Cylinders_OneClass(benchmark::State& s) { RunClosedLoop(s, CylinderWorld(), false); }
void BM_Cylinders_Homotopy(benchmark::State& s) { RunClosedLoop(s, CylinderWorld(), true); }
void BM_Boxes_OneClass(benchmark::State& s) { RunClosedLoop(s, BoxWorld(), false); }
void BM_Boxes_Homotopy(benchmark::State& s) { RunClosedLoop(s, BoxWorld(), true); }

BENCHMARK(BM_Cylinders_OneClass)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(600);
BENCHMARK(BM_Cylinders_Homotopy)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(600);
BENCHMARK(BM_Boxes_OneClass)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(600);
BENCHMARK(BM_Boxes_Homotopy)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(600);

}  // namespace

BENCHMARK_MAIN();
