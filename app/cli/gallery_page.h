// The gallery's folder layout and its page: gallery.md (a table: instruction, skill
// checks, no-fall, figures, the reason of each failure), gallery.json and gallery.png
// (every instruction's contact sheet with its verdict as caption).
//
// Layout under the gallery folder:
//   runs/NN-slug/project.toml   the base project with this instruction
//   runs/NN-slug/run/<name>-<date>/   the `grove run` folder (report.json last, atomically)
//   runs/NN-slug/outcome.json   written atomically when the run process ended: exit code,
//                               run folder, the tail of its output
//   runs/NN-slug/log.txt        the run's output
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace grove::cli {

struct GalleryEntry {
  int index = 0;             // 1-based position in the list
  std::string instruction;
  std::string dir;           // runs/NN-slug (absolute)
};

// "NN-words-of-the-instruction" (lower case, [a-z0-9-], at most 48 characters).
std::string gallery_slug(int index, const std::string& instruction);

// Instructions of a list file: one per line, blank lines and '#' comments skipped.
// Throws std::runtime_error naming the file when it cannot be read or has none.
std::vector<std::string> read_instruction_list(const std::string& path);

// True when the entry's run finished for good with the same settings: outcome.json exists,
// names `settings` (a digest of the entry's project and the run options, so a changed base
// project, solver or budget runs again), and either the run wrote its report (exit 0 or 1)
// or the project was refused (exit 3: the same input is refused again). Crashed or
// interrupted runs are not complete.
bool gallery_entry_complete(const GalleryEntry& e, const std::string& settings);

// Writes outcome.json of an entry (atomic).
void write_gallery_outcome(const GalleryEntry& e, int exit_code, const std::string& output_tail,
                           const std::string& settings);

// A short stable digest (FNV-1a 64, hex) of a text.
std::string gallery_digest(const std::string& text);

struct GallerySummary {
  int total = 0, passed = 0, ran = 0;
  std::string markdown_path, json_path, png_path;
  std::string png_error;  // why the overview was not written, when it was not
};

// Reads every entry's outcome and report and writes gallery.md, gallery.json and
// gallery.png into `out_dir`.
GallerySummary write_gallery_page(const std::string& out_dir, const std::vector<GalleryEntry>& entries,
                                  const std::string& solver);

}  // namespace grove::cli
