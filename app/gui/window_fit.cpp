#include "app/gui/window_fit.hpp"

#include <algorithm>

namespace pushsim::app {

ScreenRect fitWindow(int width, int height, const std::optional<ScreenRect>& work_area,
                     const WindowFitDef& def) {
  const bool automatic_w = width <= 0;
  const bool automatic_h = height <= 0;
  ScreenRect out;
  out.width = automatic_w ? def.default_width : width;
  out.height = automatic_h ? def.default_height : height;
  if (!work_area || work_area->width <= 0 || work_area->height <= 0) return out;
  const ScreenRect& a = *work_area;
  // the default size keeps the margin and room for a title bar; an explicit one only has to
  // fit on the work area (a screen without a window manager, such as Xvfb's, has no title
  // bars: there a window of the screen's size is what was asked for)
  const int max_w = automatic_w ? a.width - 2 * def.margin : a.width;
  const int max_h = automatic_h ? a.height - def.decoration - 2 * def.margin : a.height;
  out.width = std::max(def.min_width, std::min(out.width, max_w));
  out.height = std::max(def.min_height, std::min(out.height, max_h));
  out.x = a.x + std::max(0, (a.width - out.width) / 2);
  const int room = a.height - out.height;  // above and below the client area
  out.y = a.y + (room >= def.decoration ? def.decoration + (room - def.decoration) / 2 : std::max(0, room));
  return out;
}

}  // namespace pushsim::app
