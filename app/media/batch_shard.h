// Sharded render batches: `grove render --batch B.toml --shard i/n` renders items i, i+n,
// i+2n, ... of the batch's fixed item order (run_batch) and writes its own manifest;
// merge_batch_shards joins the n shard manifests into the manifest.jsonl the unsharded
// batch writes. Shards share the output folder (a shared filesystem on a cluster); each
// resumes like the whole batch (images already on disk are skipped).
#pragma once

#include <cstddef>
#include <string>

namespace grove::render {

struct Shard {
  int index = 0;
  int count = 1;  // 1 = the whole batch
};

// "i/n" with 0 <= i < n; throws std::invalid_argument naming the text.
Shard parse_shard(const std::string& text);
// Round-robin assignment: deterministic and balanced whatever the item count.
inline bool in_shard(size_t item, const Shard& s) { return item % size_t(s.count) == size_t(s.index); }
// "manifest.jsonl" for the whole batch, "manifest.shard-I-of-N.jsonl" for a shard.
std::string shard_manifest_name(const Shard& s);

// Writes out_dir/manifest.jsonl from the `shards` shard manifests after checking each
// listed image exists. Throws std::runtime_error naming the missing shard manifest or
// image (and the --shard to run again). Returns the manifest path.
std::string merge_batch_shards(const std::string& out_dir, int shards);

}  // namespace grove::render
