# Headless rendering (OSMesa + MuJoCo), overlays, H.264/MP4 video and PNG figures (issue #8).
bipednav_library(NAME bipednav_sim_render
  SOURCES
    rgb_image.cpp
    osmesa_context.cpp
    offscreen_model.cpp
    camera_control.cpp
    chase_camera.cpp
    ray_clearance.cpp
    overlay_scene.cpp
    text_overlay.cpp
    offscreen_renderer.cpp
    video_encoder.cpp
    video_probe.cpp
    png_io.cpp
    figure_strip.cpp
    figure_layout.cpp
    figure_decor.cpp
    image_decor.cpp
    frame_clock.cpp
    video_recorder.cpp
    figure_recorder.cpp
  DEPS bipednav_nav_common bipednav_mujoco bipednav_sim_sensors Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::OSMESA PkgConfig::LIBAV PNG::PNG)
