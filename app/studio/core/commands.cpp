#include "app/studio/core/commands.h"

#include <type_traits>

namespace grove::studio {

std::string command_name(const Command& c) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, NewProject>) return "new";
        else if constexpr (std::is_same_v<T, OpenProject>) return "open";
        else if constexpr (std::is_same_v<T, SaveProject>) return "save";
        else if constexpr (std::is_same_v<T, SetInstruction>) return "instruction";
        else if constexpr (std::is_same_v<T, SetAuthor>) return "author-settings";
        else if constexpr (std::is_same_v<T, TestConnection>) return "test-connection";
        else if constexpr (std::is_same_v<T, Author>) return "author";
        else if constexpr (std::is_same_v<T, SetProgram>) return "program";
        else if constexpr (std::is_same_v<T, SetWeight>) return "weight";
        else if constexpr (std::is_same_v<T, SetPreview>) return "preview";
        else if constexpr (std::is_same_v<T, PreviewSettings>) return "preview-settings";
        else if constexpr (std::is_same_v<T, SimControl>) return "sim";
        else if constexpr (std::is_same_v<T, SimSpeed>) return "speed";
        else if constexpr (std::is_same_v<T, TrainSettings>) return "train-settings";
        else if constexpr (std::is_same_v<T, TrainStart>) return "train";
        else if constexpr (std::is_same_v<T, TrainControl>) return "train-control";
        else if constexpr (std::is_same_v<T, PlayBest>) return "play-best";
        else if constexpr (std::is_same_v<T, CompareStyles>) return "compare-styles";
        else if constexpr (std::is_same_v<T, RecordVideo>) return "video";
        else if constexpr (std::is_same_v<T, ContactSheet>) return "sheet";
        else if constexpr (std::is_same_v<T, RenderBatch>) return "render-batch";
        else if constexpr (std::is_same_v<T, Screenshot>) return "screenshot";
        else if constexpr (std::is_same_v<T, ViewStyle>) return "style";
        else if constexpr (std::is_same_v<T, ViewOverlay>) return "overlay";
        else if constexpr (std::is_same_v<T, ViewCamera>) return "camera";
        else if constexpr (std::is_same_v<T, Quit>) return "quit";
        else if constexpr (std::is_same_v<T, MeasureFrames>) return "measure";
        else if constexpr (std::is_same_v<T, LayoutCheck>) return "layout-check";
        else if constexpr (std::is_same_v<T, ShowPanel>) return "panel";
        else return "log";
      },
      c);
}

bool is_window_command(const Command& c) {
  return std::holds_alternative<Screenshot>(c) || std::holds_alternative<ViewStyle>(c) ||
         std::holds_alternative<ViewOverlay>(c) || std::holds_alternative<ViewCamera>(c) ||
         std::holds_alternative<Quit>(c) || std::holds_alternative<MeasureFrames>(c) ||
         std::holds_alternative<LayoutCheck>(c) || std::holds_alternative<ShowPanel>(c);
}

uint64_t Commands::push(Command c) {
  std::lock_guard<std::mutex> lock(mu_);
  uint64_t seq = next_++;
  queue_.push_back({seq, std::move(c)});
  return seq;
}

std::vector<Queued> Commands::drain() {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<Queued> out(std::make_move_iterator(queue_.begin()),
                          std::make_move_iterator(queue_.end()));
  queue_.clear();
  return out;
}

uint64_t Commands::last_seq() const {
  std::lock_guard<std::mutex> lock(mu_);
  return next_ - 1;
}

}  // namespace grove::studio
