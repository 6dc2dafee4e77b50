#include "viewer_settings.h"

#include <string_view>

#include "eye_panel.h"  // [EYES]
#include "post_panel.h"
#include "skin_panel.h"
#include "sss_panel.h"

namespace ira::view {

Status applyViewerSettings(render::Renderer& renderer, const std::vector<std::string>& settings) {
  for (const std::string& setting : settings) {
    const std::size_t eq = setting.find('=');
    if (eq == std::string::npos || eq == 0) {
      return Error::invalidInput("--set '" + setting + "': expected KEY=VALUE");
    }
    const std::string_view key(setting.data(), eq);
    const std::string_view value(setting.data() + eq + 1, setting.size() - eq - 1);
    if (key.starts_with("sss.") || key == "panel.sss_open") {
      IRA_TRY(applySssSetting(renderer, key, value));
    } else if (key.starts_with("eyes.") || key == "panel.eyes_open") {  // [EYES]
      IRA_TRY(applyEyeSetting(renderer, key, value));
    } else if (key.starts_with("post.")) {
      IRA_TRY(applyPostSetting(renderer, key, value));
    } else {
      IRA_TRY(applySkinSetting(renderer, key, value));
    }
  }
  return {};
}

}  // namespace ira::view
