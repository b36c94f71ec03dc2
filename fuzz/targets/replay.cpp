// The replay parser (app/replay_parser) and the timeline resolved from what it accepts
// (app/replay_timeline: the scenario, frame times, widget names, ramps): every input is either
// refused with a ReplayError or ScenarioError (FILE:LINE:COL: message) or gives a timeline.
// Includes resolve against assets/replays/, as for the examples that seed the corpus.
#include "app/replay/replay_parser.hpp"
#include "app/replay/replay_timeline.hpp"
#include "app/scenario/scenario.hpp"
#include "fuzz/fuzz_target.hpp"

FORMFLIGHT_FUZZ_TARGET(replay) {
  try {
    ff::ReplayScript script = ff::parse_replay_text(input, "fuzz.replay", FORMFLIGHT_ASSET_DIR "/replays");
    const ff::ReplayTimeline timeline = ff::resolve_replay(std::move(script), FORMFLIGHT_ASSET_DIR);
    (void)timeline;
  } catch (const ff::ReplayError&) {
  } catch (const ff::ScenarioError&) {
  }
}
