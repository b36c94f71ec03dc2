#pragma once
// Reads replay files (docs/REPLAY.md) into a ReplayScript: one statement per line, `#` comments,
// double-quoted strings with \" and \\ escapes, includes expanded in place (relative to the
// including file; a file that includes itself, directly or through others, is an error).
// Everything that can be checked without the scenario is checked here: statement and parameter
// names (an unknown one lists the valid ones), values and their ranges, time stamps in order,
// header statements only before the first stamp, snapshot names. Errors throw ReplayError
// "FILE:LINE:COL: message" at the offending word.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "app/replay/replay_script.hpp"

namespace ff {

ReplayScript parse_replay_file(const std::filesystem::path& file);
// Same, from text: `source_name` names it in messages and includes resolve against base_dir.
ReplayScript parse_replay_text(std::string_view text, const std::string& source_name,
                               const std::filesystem::path& base_dir);

// One input statement (mouse move|press|release, wheel, key press|release, text; docs/REPLAY.md
// "Input events") as its event, with the replay syntax (words, strings, comments). Throws
// ReplayError "SOURCE:LINE:COL: message" for a malformed line or another statement. Live mode's
// input channel reads its lines with it (app/live/live_input.hpp adds its limits).
render::InputEvent parse_input_statement(std::string_view line, const std::string& source_name, int line_number);

// The key names of `key press NAME` (render::OverlayKey in order): "tab", "left", ..., "page_up", ..., "super".
const std::vector<std::string>& replay_key_names();
std::string replay_key_name(render::OverlayKey key);

}  // namespace ff
