#include "app/studio/engine_parts.h"

#include <stdexcept>

#include "app/studio/commands.h"
#include "engine/model/model_loader.h"
#include "engine/project/project_file.h"
#include "render/scene.h"

namespace grove::studio {
namespace {

const char* kNoAuthor = "authoring unavailable: engine/reward authors not built yet";
const char* kNoPreview = "preview unavailable: engine/plan/preview.h not built yet";
const char* kNoTraining = "training unavailable: engine/learn/trainer.h not built yet";
const char* kNoScorer = "scoring unavailable: engine/reward/score scorers not built yet";
const char* kNoExport = "export unavailable: render writers not built yet";

class Parts : public EngineParts {
 public:
  explicit Parts(LogFn log) : log_(std::move(log)) {}

  void describe(StudioState& st) override {
    st.instruction.unavailable = kNoAuthor;
    st.reward.unavailable = kNoAuthor;
    st.preview.unavailable = kNoPreview;
    st.training.unavailable = kNoTraining;
    st.scoring.unavailable = kNoScorer;
    st.exports.status = kNoExport;
  }
  // Loads the project's model; the viewport shows its defined pose until something moves it.
  void open_project(const project::Project& p, StudioState& st) override {
    auto& vp = st.viewport;
    vp.spec.reset();
    vp.body_states.clear();
    vp.contacts.clear();
    vp.model_error.clear();
    std::string path = p.resolve(p.model.path);
    try {
      model::LoadOptions lo;
      lo.strict = p.model.strict;
      spec_ = std::make_shared<const model::ModelSpec>(model::load_model(path, lo));
    } catch (const std::exception& e) {
      vp.model_error = std::string("model: ") + e.what();
      throw;
    }
    for (const auto& w : spec_->warnings) log_(Level::Warning, w);
    vp.spec = spec_;
    vp.body_states = render::defined_pose_states(*spec_);
    vp.contacts.assign(spec_->bodies.size(), 0);
    vp.source = "pose";
    ++vp.version;
    log_(Level::Info, "model " + spec_->name + ": " + std::to_string(spec_->bodies.size()) +
                          " bodies, " + std::to_string(spec_->actuators.size()) + " actuators");
  }
  void close_project(StudioState& st) override { spec_.reset(); }
  void store_into(project::Project& p) override {}
  void test_connection(StudioState& st) override { throw std::runtime_error(kNoAuthor); }
  void author(const project::Project& p, StudioState& st) override {
    throw std::runtime_error(kNoAuthor);
  }
  void set_program(const std::string&, const std::string&, StudioState&) override {
    throw std::runtime_error(kNoAuthor);
  }
  void set_weight(const std::string&, double, StudioState&) override {}
  void set_preview(bool on, StudioState& st) override {
    if (on) throw std::runtime_error(kNoPreview);
  }
  void preview_settings(StudioState& st) override {}
  void sim_control(int op, StudioState& st) override {
    if (op == SimControl::Play) st.preview.playing = true;
    if (op == SimControl::Pause) st.preview.playing = false;
  }
  void train_start(const project::Project&, int, StudioState&) override {
    throw std::runtime_error(kNoTraining);
  }
  void train_control(int, bool, StudioState&) override {}
  void play_best(StudioState&) override { throw std::runtime_error(kNoTraining); }
  void compare_styles(StudioState&) override { throw std::runtime_error(kNoScorer); }
  void record_video(const std::string&, double, StudioState&) override {
    throw std::runtime_error(kNoExport);
  }
  void contact_sheet(const std::string&, StudioState&) override { throw std::runtime_error(kNoExport); }
  void render_batch(const project::Project&, StudioState&) override {
    throw std::runtime_error(kNoExport);
  }
  void poll(StudioState&) override {}
  void shutdown(StudioState&) override {}

 private:
  LogFn log_;
  std::shared_ptr<const model::ModelSpec> spec_;
};

}  // namespace

std::unique_ptr<EngineParts> make_engine_parts(LogFn log) { return std::make_unique<Parts>(std::move(log)); }

}  // namespace grove::studio
