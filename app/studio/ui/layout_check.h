// The layout check behind the script's `layout-check PATH` (issue 18: every panel's text
// unclipped at 1280x720 and 1920x1080): after a frame is drawn, every visible window's
// content extent is compared with the width it has. Text that runs past a window's right
// edge (a label, a path, a row of buttons) makes the content wider than the window; wrapped
// text and full-width widgets never do. Call after the frame's windows were submitted.
#pragma once

#include <string>

namespace grove::studio {

struct LayoutReport {
  std::string json;   // {"width", "height", "windows": [...], "clipped": [names]}
  int clipped = 0;    // windows whose content is wider than they are
};

LayoutReport check_layout(int width, int height);

}  // namespace grove::studio
