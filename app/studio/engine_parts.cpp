#include "app/studio/engine_parts.h"

#include <stdexcept>

#include "app/studio/commands.h"
#include "engine/project/project_file.h"

namespace grove::studio {
namespace {

const char* kNoModel = "model loading unavailable: engine/model loader not built yet";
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
  void open_project(const project::Project& p, StudioState& st) override {
    st.viewport.model_error = kNoModel;
  }
  void close_project(StudioState& st) override {}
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
};

}  // namespace

std::unique_ptr<EngineParts> make_engine_parts(LogFn log) { return std::make_unique<Parts>(std::move(log)); }

}  // namespace grove::studio
