#include "plot/clip.hpp"

#include <cmath>

namespace mpo::plot {
namespace {

// Liang-Barsky: the parameter interval [t0, t1] of p + t d inside the area; false if none.
bool clip_segment(float x0, float y0, float x1, float y1, const Rect& a, float& t0, float& t1) {
  const float dx = x1 - x0, dy = y1 - y0;
  const float p[4] = {-dx, dx, -dy, dy};
  const float q[4] = {x0 - a.left, a.right - x0, y0 - a.top, a.bottom - y0};
  t0 = 0;
  t1 = 1;
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const float t = q[i] / p[i];
    if (p[i] < 0) {
      if (t > t1) return false;
      if (t > t0) t0 = t;
    } else {
      if (t < t0) return false;
      if (t < t1) t1 = t;
    }
  }
  return true;
}

void append_point(std::vector<float>& line, float x, float y) {
  line.push_back(x);
  line.push_back(y);
}

}  // namespace

std::vector<std::vector<float>> clip_polyline(const std::vector<float>& xy, const Rect& area) {
  std::vector<std::vector<float>> parts;
  std::vector<float> current;
  auto close = [&] {
    if (current.size() >= 4) parts.push_back(std::move(current));
    current.clear();
  };
  if (xy.size() == 2 && area.contains(xy[0], xy[1])) return {xy};
  for (std::size_t i = 2; i + 1 < xy.size(); i += 2) {
    const float x0 = xy[i - 2], y0 = xy[i - 1], x1 = xy[i], y1 = xy[i + 1];
    float t0 = 0, t1 = 0;
    if (!clip_segment(x0, y0, x1, y1, area, t0, t1)) {
      close();
      continue;
    }
    if (current.empty() || t0 > 0) {
      close();
      append_point(current, x0 + t0 * (x1 - x0), y0 + t0 * (y1 - y0));
    }
    append_point(current, x0 + t1 * (x1 - x0), y0 + t1 * (y1 - y0));
    if (t1 < 1) close();
  }
  close();
  return parts;
}

std::vector<std::vector<float>> dash_polyline(const std::vector<float>& xy, float on, float off) {
  std::vector<std::vector<float>> dashes;
  std::vector<float> dash;
  bool drawing = true;
  float left = on;  // length remaining in the current dash or gap
  for (std::size_t i = 2; i + 1 < xy.size(); i += 2) {
    float x = xy[i - 2], y = xy[i - 1];
    const float x1 = xy[i], y1 = xy[i + 1];
    float length = std::hypot(x1 - x, y1 - y);
    if (drawing && dash.empty()) append_point(dash, x, y);
    while (length > left) {
      const float f = left / length;
      x += f * (x1 - x);
      y += f * (y1 - y);
      length -= left;
      if (drawing) {
        append_point(dash, x, y);
        dashes.push_back(std::move(dash));
        dash.clear();
      } else {
        append_point(dash, x, y);
      }
      drawing = !drawing;
      left = drawing ? on : off;
    }
    left -= length;
    if (drawing) append_point(dash, x1, y1);
  }
  if (dash.size() >= 4) dashes.push_back(std::move(dash));
  return dashes;
}

}  // namespace mpo::plot
