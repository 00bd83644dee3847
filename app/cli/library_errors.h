// Runs a subcommand body and maps library exceptions to the CLI's exit codes (commands.h):
// missing GL, assets or model weights, or a scorer endpoint that does not answer -> kUnavailable; bad model, project, states or other input
// files -> kBadInput;
// invalid arguments -> kUsage. One mapping for every subcommand that renders or scores.
#pragma once

#include <stdexcept>

#include "app/cli/commands.h"
#include "engine/model/input_file.h"
#include "engine/model/model_error.h"
#include "engine/project/project_error.h"
#include "engine/sim/state_csv.h"
#include "engine/reward/score/model_store.h"
#include "engine/reward/score/scorer.h"
#include "render/gl_context.h"
#include "render/mannequin.h"
#include "app/media/render_job.h"

namespace grove::cli {

template <class F>
void guarded(F&& fn) {
  try {
    fn();
  } catch (const CliError&) {
    throw;
  } catch (const reward::score::ModelUnavailable& e) {
    throw CliError(kUnavailable, e.what());
  } catch (const reward::score::ScorerUnavailable& e) {
    throw CliError(kUnavailable, e.what());
  } catch (const render::GlUnavailable& e) {
    throw CliError(kUnavailable, e.what());
  } catch (const render::AssetError& e) {
    throw CliError(kUnavailable, e.what());
  } catch (const model::ModelError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const model::InputFileError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const sim::StateCsvError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const render::RenderInputError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const project::ProjectError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const std::invalid_argument& e) {
    throw CliError(kUsage, e.what());
  }
}

}  // namespace grove::cli
