// Helpers for the sim tests: ODE messages become test failures, models load from models/.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "engine/model/model_loader.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/world.h"

namespace grove::sim::testing {

// Installs (for the test's lifetime) an ODE message sink that fails the current test.
class OdeMessagesFail {
 public:
  OdeMessagesFail() {
    prev_ = set_ode_message_sink([](const OdeMessage& m) {
      ADD_FAILURE() << "ODE message (kind " << static_cast<int>(m.kind) << ", " << m.number
                    << "): " << m.text;
    });
  }
  ~OdeMessagesFail() { set_ode_message_sink(prev_); }

 private:
  OdeMessageSink prev_;
};

inline std::string model_path(const std::string& name) {
  return std::string(GROVE_SOURCE_DIR) + "/models/" + name;
}

inline std::shared_ptr<const model::ModelSpec> load(const std::string& name) {
  return std::make_shared<const model::ModelSpec>(model::load_model(model_path(name)));
}

}  // namespace grove::sim::testing
