#include "tools/cli/run_observers.hpp"

#include <cstdio>
#include <iomanip>

#include "sim/render/text_overlay.hpp"
#include "sim/run/nav_overlay.hpp"
#include "sim/run/scenario_extent.hpp"

namespace bipednav::cli {

Result<std::unique_ptr<RunObservers>> RunObservers::Create(const sim::RunOptions& options, const sim::Simulation& sim,
                                                           const sim::Scenario& scenario, const CommandIo& io) {
  std::unique_ptr<RunObservers> o(new RunObservers(options, scenario, io));
  if (!options.video_path.empty()) {
    sim::render::VideoRecorderConfig v;
    v.path = options.video_path;
    v.width = options.video_width;
    v.height = options.video_height;
    v.fps = options.video_fps;
    v.target_body = "base";
    if (options.video_top_down) {
      v.camera = sim::render::CameraMode::kTopDown;
      if (scenario.walls) {
        v.top_down_bounds.min = scenario.walls->min;
        v.top_down_bounds.max = scenario.walls->max;
      } else {
        v.top_down_bounds.min = Eigen::Vector2d(scenario.robot.start.x - 5, scenario.robot.start.y - 5);
        v.top_down_bounds.max = Eigen::Vector2d(scenario.robot.start.x + 5, scenario.robot.start.y + 5);
      }
    }
    try {
      auto rec = sim::render::VideoRecorder::Create(*sim.world().model(), v);
      if (!rec) return MakeError("--video " + options.video_path + ": " + rec.error());
      o->video_ = std::move(*rec);
    } catch (const std::exception& e) {
      return MakeError("--video " + options.video_path + ": " + e.what());
    }
  }
  if (!options.figure_path.empty()) {
    sim::render::FigureRecorderConfig f;
    f.path = options.figure_path;
    f.times_s = options.figure_times;
    f.bounds = sim::ScenarioExtent(scenario);  // plus the route walked, at the end
    f.legend = sim::NavOverlayLegend(scenario);
    try {
      auto rec = sim::render::FigureRecorder::Create(*sim.world().model(), f);
      if (!rec) return MakeError("--figure " + options.figure_path + ": " + rec.error());
      o->figure_ = std::move(*rec);
    } catch (const std::exception& e) {
      return MakeError("--figure " + options.figure_path + ": " + e.what());
    }
  }
  return o;
}

sim::render::OverlayScene RunObservers::Overlay(const sim::StepView& v) const {
  return sim::BuildNavOverlay(sim::OverlayInputs{v.navigator, scenario_, v.goal_index, travelled_});
}

void RunObservers::OnStep(const sim::StepView& v) {
  const double t = v.sim.time();
  const Pose2D planar = ToPose2D(v.sim.ControllerState().base_in_world);
  if (travelled_.empty() || (travelled_.back() - Eigen::Vector2d(planar.x, planar.y)).norm() > 0.05) {
    travelled_.emplace_back(planar.x, planar.y);
  }
  if (options_.verbose) {
    for (const nav::ExecutiveEvent& e : v.exec.events) {
      io_.err << "[t=" << std::fixed << std::setprecision(2) << e.time << "] " << nav::ToString(e.from) << " -> "
              << nav::ToString(e.to) << ": " << e.reason << "\n";
    }
  }
  // Localisation: the weakly constrained directions, when they change (proprioception holds them).
  if (options_.verbose && v.sensors.lidar) {
    const std::string& weak = v.navigator.last_sweep_report().weak_directions;
    if (weak != last_weak_directions_) {
      io_.err << "[t=" << std::fixed << std::setprecision(2) << t << "] localisation: "
              << (weak.empty() ? std::string("every planar direction constrained by LOAM")
                               : "weakly constrained: " + weak + " (proprioception alone there)")
              << "\n";
      last_weak_directions_ = weak;
    }
  }
  if (options_.verbose && t - last_verbose_ >= 1.0 - 1e-9) {
    last_verbose_ = t;
    const Pose2D e = v.navigator.EstimatedPose();
    const Pose2D g = v.navigator.executive().goal().pose;
    io_.err << "[t=" << std::fixed << std::setprecision(2) << t << "] " << nav::ToString(v.exec.state)
            << " estimate (" << e.x << ", " << e.y << ", " << e.yaw << ") truth (" << planar.x << ", " << planar.y << ", "
            << planar.yaw << ") to goal " << Distance(e, g) << " m, " << AngleDiff(g.yaw, e.yaw) << " rad; teb "
            << static_cast<int>(v.navigator.local_plan().status) << " cmd (" << v.exec.command.vx << ", "
            << v.exec.command.wz << ")\n";
  }
  if (video_ && video_error_.empty() && video_->FrameDue(t)) {
    const sim::render::OverlayScene overlay = Overlay(v);
    const auto text = sim::render::MakeStatusText(t, nav::ToString(v.exec.state), v.exec.command.vx, v.exec.command.wz);
    auto pushed = video_->Capture(*v.sim.world().data(), overlay, text);
    if (!pushed) video_error_ = pushed.error();
  }
  navigator_ = &v.navigator;
  goal_index_ = v.goal_index;
  if (figure_ && figure_error_.empty() && figure_->SnapshotDue(t)) {
    auto added = figure_->Capture(*v.sim.world().data(), Overlay(v));
    if (!added) figure_error_ = added.error();
  }
  if (options_.progress && t - last_progress_ >= 0.5) {
    last_progress_ = t;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    io_.err << "\r" << scenario_.name << "  t=" << std::fixed << std::setprecision(1) << t << "/" << scenario_.duration
            << " s  " << nav::ToString(v.exec.state) << "  goal " << (v.goal_index + 1) << "/" << scenario_.goals.size()
            << "  RTF " << std::setprecision(1) << (wall > 0 ? t / wall : 0.0);
    if (video_) io_.err << "  video " << video_->frames_written() << " frames";
    io_.err << "   " << std::flush;
  }
}

void RunObservers::Finish(const sim::Simulation& sim, const sim::RunMetrics& /*metrics*/) {
  if (options_.progress) io_.err << "\n";
  if (figure_ && figure_error_.empty()) {
    sim::render::OverlayScene overlay;
    if (navigator_) overlay = sim::BuildNavOverlay(sim::OverlayInputs{*navigator_, scenario_, goal_index_, travelled_});
    auto done = figure_->Finish(*sim.world().data(), overlay, travelled_);
    if (!done) figure_error_ = done.error();
  }
  if (!figure_error_.empty()) io_.err << "bipednav run: figure: " << figure_error_ << "\n";
  if (video_) {
    auto closed = video_->Close();
    if (!closed) video_error_ = closed.error();
    if (!video_error_.empty()) io_.err << "bipednav run: video: " << video_error_ << "\n";
  }
}

}  // namespace bipednav::cli
