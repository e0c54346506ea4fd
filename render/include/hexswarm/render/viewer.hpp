#pragma once
// The replay viewer's files (render/viewer/: static HTML, CSS and JavaScript, built into the binary) and
// the frames' palette for it, so that the viewer draws with the colours the PNG frames use.
#include <string>
#include <string_view>
#include <vector>

namespace hexswarm::render {

struct ViewerAsset {
  std::string name;        // index.html, viewer.js, viewer.css
  std::string_view bytes;
};

const std::vector<ViewerAsset>& viewer_assets();
// The asset named `name`, or nullptr.
const ViewerAsset* viewer_asset(const std::string& name);

// palette.js: `const PALETTE = {...}`, the frames' colours by cell state, activity, period, task state
// and robot type, as [r, g, b].
std::string palette_script();

}  // namespace hexswarm::render
