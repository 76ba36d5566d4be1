# Render module suites (issue #8). OSMesa renders in software, so these need no display or GPU.
add_library(bipednav_render_test_support STATIC test_scene.cpp)
_bipednav_common(bipednav_render_test_support)
target_link_libraries(bipednav_render_test_support PUBLIC bipednav_mujoco Eigen3::Eigen)

bipednav_test(NAME bipednav_render_offscreen_test
  SOURCES offscreen_renderer_test.cpp
  DEPS bipednav_sim_render bipednav_render_test_support
  LABELS sim)
bipednav_test(NAME bipednav_render_overlay_test
  SOURCES overlay_scene_test.cpp camera_control_test.cpp
  DEPS bipednav_sim_render bipednav_render_test_support
  LABELS sim)
bipednav_test(NAME bipednav_render_video_test
  SOURCES video_encoder_test.cpp
  DEPS bipednav_sim_render bipednav_render_test_support
  LABELS sim)
bipednav_test(NAME bipednav_render_png_test
  SOURCES png_figure_test.cpp
  DEPS bipednav_sim_render
  LABELS unit)
bipednav_test(NAME bipednav_render_recorder_test
  SOURCES recorder_test.cpp
  DEPS bipednav_sim_render bipednav_render_test_support
  LABELS sim)
bipednav_test(NAME bipednav_render_framing_test
  SOURCES figure_framing_test.cpp
  DEPS bipednav_sim_run bipednav_render_test_support
  LABELS sim)
bipednav_test(NAME bipednav_render_chase_camera_test
  SOURCES chase_camera_test.cpp
  DEPS bipednav_sim_render bipednav_sim_world bipednav_sim_scenario
  LABELS sim)
