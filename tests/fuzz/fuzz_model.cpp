// libFuzzer: MJCF or URDF text -> importer -> validation -> World -> 50 steps.
// Every input must end in a ModelError or a World that steps (Diverged is fine); any other
// exception, a sanitizer report or a signal is a bug. GROVE_FUZZ_FORMAT picks the root
// element the seed corpus uses; the importer itself decides by the root it finds.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <string>

#include "engine/model/model_loader.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/world.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 20)) return 0;
  static bool quiet = [] {
    grove::sim::set_ode_message_sink({});  // ODE warnings are expected here; only record them
    return true;
  }();
  (void)quiet;
  std::string text(reinterpret_cast<const char*>(data), size);
  std::shared_ptr<const grove::model::ModelSpec> spec;
  try {
    // A virtual path in a directory without files: includes and meshes resolve to nothing.
    spec = std::make_shared<const grove::model::ModelSpec>(
        grove::model::load_model_from_string(text, "/nonexistent/fuzz." GROVE_FUZZ_FORMAT));
  } catch (const grove::model::ModelError&) {
    return 0;
  }
  try {
    grove::sim::World w(spec);
    std::vector<double> ctrl(w.actuator_count(), 0.5);
    w.set_controls(ctrl, grove::sim::ControlMode::Position);
    for (int i = 0; i < 50; ++i)
      if (w.step() == grove::sim::Status::Diverged) w.reset();
    for (float v : w.body_states())
      if (!(v == v)) std::abort();  // NaN leaked out of the World
  } catch (const std::invalid_argument&) {
    // World's own refusal of a spec (documented); fine
  }
  return 0;
}
