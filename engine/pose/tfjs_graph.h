// TfjsGraph: a TensorFlow.js graph model (model.json + its .bin weight files) executed on
// LibTorch, one torch op per TFJS op. Tensors keep TensorFlow's semantics (NHWC images,
// HWIO filters, int32 indices); only convolutions see NCHW, through a zero-copy view.
// LibTorch stays inside the .cpp files: this header is plain C++.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace grove::pose {

// Any problem with a model file or a run: names the file, node and op.
struct TfjsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A dense tensor crossing the interface: float32 or int32 values, row-major.
struct NdArray {
  std::vector<int64_t> shape;
  std::vector<float> f;    // used when !is_int
  std::vector<int32_t> i;  // used when is_int
  bool is_int = false;
  int64_t numel() const;
  float at(int64_t k) const { return is_int ? static_cast<float>(i[k]) : f[k]; }
};

struct TfjsSignature {
  std::string key;        // signature name ("input:0", "output_0", ...)
  std::string node_ref;   // "name" or "name:index"
  std::string dtype;      // "DT_FLOAT", "DT_INT32"
  std::vector<int64_t> shape;  // -1 for unknown dimensions
};

class TfjsGraph {
 public:
  // Reads model_json and the weight files its manifest names (beside it). Throws TfjsError
  // for missing/short files, unknown dtypes, unsupported ops (all listed at once) and bad refs.
  static TfjsGraph load(const std::string& model_json);
  TfjsGraph(TfjsGraph&&) noexcept;
  TfjsGraph& operator=(TfjsGraph&&) noexcept;
  ~TfjsGraph();

  const std::vector<TfjsSignature>& inputs() const;
  const std::vector<TfjsSignature>& outputs() const;
  // Op type -> number of nodes, for reports.
  std::map<std::string, int> op_counts() const;
  const std::string& path() const;

  // Feeds inputs by placeholder name ("input" or the signature key "input:0") and returns the
  // requested outputs (signature keys or node refs; empty = every signature output), keyed as
  // asked. Throws TfjsError naming the node whose op failed.
  // op_ms: when given, milliseconds spent per op type are added to it (grove bench pose).
  std::map<std::string, NdArray> run(const std::map<std::string, NdArray>& feeds,
                                     const std::vector<std::string>& fetches = {},
                                     std::map<std::string, double>* op_ms = nullptr) const;

 private:
  struct Impl;
  explicit TfjsGraph(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Limits the LibTorch intra-op threads of this process (bench: one core).
void set_torch_threads(int n);

}  // namespace grove::pose
