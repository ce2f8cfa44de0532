// Writing a configuration a tool made (`mpo tune`, `mpo calibrate`): the text is loaded by
// load_config from a file beside the destination first, and only then renamed over it, so
// a file the loader rejects (ConfigError naming the key) is never left behind and the
// destination is never half-written. Relative paths in the text (a profile) resolve from
// the destination's folder, which the check file shares.
#pragma once

#include <string>

namespace mpo {

void write_checked_config(const std::string& path, const std::string& text);

}  // namespace mpo
