// Private to engine/pose: the parsed graph node and the op table of the TFJS runner.
// Includes LibTorch; only tfjs_graph.cpp and tfjs_ops.cpp include it.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace grove::pose::tfjs {

// One graph node as model.json gives it; attributes stay JSON and are decoded on demand.
struct Node {
  std::string name;
  std::string op;
  std::vector<std::string> inputs;  // refs "name" / "name:index"; control deps ("^x") dropped
  nlohmann::json attr;
  // Filled at load: the prepared (torch-layout) filter for convolutions with a const filter.
  torch::Tensor prepared_filter;
};

// Attribute readers; missing attributes give the fallback.
std::string attr_s(const Node& n, const std::string& key, const std::string& fallback = "");
int64_t attr_i(const Node& n, const std::string& key, int64_t fallback = 0);
double attr_f(const Node& n, const std::string& key, double fallback = 0.0);
bool attr_b(const Node& n, const std::string& key, bool fallback = false);
std::vector<int64_t> attr_ilist(const Node& n, const std::string& key);
std::vector<std::string> attr_slist(const Node& n, const std::string& key);
std::string attr_type(const Node& n, const std::string& key, const std::string& fallback = "");

// An op: the node and its evaluated inputs -> its outputs (output k is "name:k").
using OpFn = std::function<std::vector<torch::Tensor>(const Node&, const std::vector<torch::Tensor>&)>;
// nullptr when the op is not supported.
const OpFn* find_op(const std::string& op);
std::vector<std::string> supported_ops();
// Converts a constant filter to the torch layout the op uses (so it happens once at load);
// undefined tensor when the op has no prepared filter.
torch::Tensor prepare_filter(const Node& n, const torch::Tensor& filter);

// "DT_FLOAT" -> kFloat etc.; throws std::invalid_argument for others.
torch::ScalarType scalar_type_of(const std::string& tf_dtype);

}  // namespace grove::pose::tfjs
