#include "sim/render/text_overlay.hpp"

#include <cstdio>

namespace bipednav::sim::render {
namespace {

std::string Join(const std::vector<std::pair<std::string, std::string>>& lines, bool keys) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) out += '\n';
    out += keys ? lines[i].first : lines[i].second;
  }
  return out;
}

}  // namespace

std::string TextOverlay::KeyColumn() const { return Join(lines, true); }
std::string TextOverlay::ValueColumn() const { return Join(lines, false); }

TextOverlay MakeStatusText(double sim_time_s, const std::string& navigator_state, double cmd_vx_mps,
                           double cmd_wz_radps) {
  char time_text[64];
  std::snprintf(time_text, sizeof(time_text), "%.2f s", sim_time_s);
  char cmd_text[96];
  std::snprintf(cmd_text, sizeof(cmd_text), "vx %.2f m/s  wz %.2f rad/s", cmd_vx_mps, cmd_wz_radps);
  TextOverlay text;
  text.lines = {{"Time", time_text}, {"State", navigator_state}, {"Cmd", cmd_text}};
  return text;
}

}  // namespace bipednav::sim::render
