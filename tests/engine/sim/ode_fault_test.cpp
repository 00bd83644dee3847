// ODE faults are contained: specs that make ODE fail an internal check (built in code, past
// the validation that normally rejects them) never end the process. The World reports
// Diverged, names the fault, steps again after reset, and is destroyed cleanly.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/model/model_loader.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/world.h"
#include "tests/engine/sim/sim_test_util.h"
#include "tests/engine/sim/spec_builders.h"

namespace grove::sim {
namespace {

// Records ODE messages instead of failing: these tests provoke them on purpose.
class OdeMessagesRecorded {
 public:
  OdeMessagesRecorded() {
    prev_ = set_ode_message_sink([this](const OdeMessage&) { ++count; });
  }
  ~OdeMessagesRecorded() { set_ode_message_sink(prev_); }
  int count = 0;

 private:
  OdeMessageSink prev_;
};

// Steps a World built from `spec` for `steps` steps, resetting after each divergence.
// Returns the number of ODE faults the World contained.
int step_hostile(std::shared_ptr<const model::ModelSpec> spec, int steps, std::string* last_fault) {
  World w(spec);
  for (int i = 0; i < steps; ++i) {
    if (w.step() == Status::Diverged) {
      EXPECT_FALSE(w.last_warning().empty());
      w.reset();
    }
    for (float v : w.body_states()) EXPECT_TRUE(std::isfinite(v));
  }
  *last_fault = w.last_fault();
  return w.ode_faults();
}

// Issue #21: cartpole with damping="4.9e-324" (subnormal) aborted `grove sim` (SIGABRT).
TEST(OdeFault, SubnormalDampingIsContained) {
  OdeMessagesRecorded rec;
  auto base = testing::load("cartpole.xml");
  auto spec = std::make_shared<model::ModelSpec>(*base);
  for (auto& j : spec->joints) j.damping = 4.9e-324;
  std::string fault;
  int faults = step_hostile(spec, 200, &fault);
  // Before, the process aborted here. Now: contained, named, counted.
  EXPECT_GT(faults, 0) << "the hostile spec no longer provokes ODE: the test proves nothing";
  EXPECT_NE(fault.find("ODE internal check failed"), std::string::npos) << fault;
  EXPECT_NE(fault.find("body 'cart', joint 'slider'"), std::string::npos) << fault;
}

// Issue #21: a URDF collision origin at z = 1e308 (finite) made ODE fail bSafeNormalize4Fault
// and the unwound step left a job list whose destructor threw: std::terminate. Validation now
// refuses the file; the spec is patched in code to reach the World anyway.
TEST(OdeFault, HugeGeomOffsetIsContained) {
  OdeMessagesRecorded rec;
  std::string urdf = testing::model_path("../tests/testdata/models/bad/urdf_huge_origin.urdf");
  EXPECT_THROW(model::load_model(urdf), model::ModelError);
  auto base = std::make_shared<model::ModelSpec>(model::load_model_from_string(
      "<robot name='r'><link name='base'><inertial><mass value='1'/><inertia ixx='0.1' iyy='0.1' izz='0.1'/>"
      "</inertial><collision><origin xyz='0 0 1'/><geometry><box size='0.1 0.1 0.1'/></geometry></collision></link>"
      "<link name='arm'><inertial><mass value='1'/><inertia ixx='0.1' iyy='0.1' izz='0.1'/></inertial></link>"
      "<joint name='j' type='revolute'><parent link='base'/><child link='arm'/><axis xyz='0 1 0'/>"
      "<limit lower='-1' upper='1' effort='10' velocity='1'/></joint></robot>",
      "huge.urdf", model::LoadOptions{false, {}, true}));
  for (auto& g : base->geoms) g.pos = {0, 0, 1e308};
  std::string fault;
  int faults = step_hostile(base, 100, &fault);
  if (faults > 0) {
    EXPECT_NE(fault.find("ODE failed during step"), std::string::npos) << fault;
  }
}

// After the fault budget a World stays Diverged for good (reset does not revive it), and it is
// destroyed without ODE's teardown running on the faulted objects.
TEST(OdeFault, BudgetEndsStepping) {
  OdeMessagesRecorded rec;
  auto spec = std::make_shared<model::ModelSpec>(*testing::load("cartpole.xml"));
  for (auto& j : spec->joints) j.damping = 4.9e-324;
  World w(spec);
  int diverged = 0;
  for (int i = 0; i < 3 * kMaxOdeFaults; ++i)
    if (w.step() == Status::Diverged) {
      ++diverged;
      w.reset();
    }
  EXPECT_EQ(w.ode_faults(), kMaxOdeFaults);
  EXPECT_EQ(diverged, 3 * kMaxOdeFaults);
  EXPECT_EQ(w.step(), Status::Diverged);
  EXPECT_NE(w.last_fault().find("not stepped again"), std::string::npos) << w.last_fault();
  EXPECT_NE(w.last_warning().find("not stepped again"), std::string::npos) << w.last_warning();
  // Before the budget ran out, each fault rebuilt the world: it could step to the fault again.
  EXPECT_NE(w.last_fault().find("body 'cart', joint 'slider'"), std::string::npos) << w.last_fault();
}

// A healthy World next to faulted ones is unaffected.
TEST(OdeFault, HealthyWorldAfterFaults) {
  testing::OdeMessagesFail guard;
  World w(testing::load("cartpole.xml"));
  for (int i = 0; i < 100; ++i) ASSERT_EQ(w.step(), Status::Ok) << w.last_warning();
  EXPECT_EQ(w.ode_faults(), 0);
}

}  // namespace
}  // namespace grove::sim
