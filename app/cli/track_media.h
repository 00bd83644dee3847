// Reference-beside-tracked pictures of `grove track eval`: per motion source one contact sheet
// and one video of a clip, the tracked G1 in front and the reference (kinematic, at the clip's
// root pose and angles) beside it, 1 m to its left.
#pragma once

#include <string>
#include <vector>

#include "engine/track/track_train.h"

namespace grove::cli {

void write_track_sheets(const track::TrackSetup& setup, const std::vector<int>& clips, const track::EvalSummary& eval,
                        const std::vector<track::RolloutTrace>& traces, const std::string& out_dir,
                        const std::string& backend, bool quiet);

}  // namespace grove::cli
