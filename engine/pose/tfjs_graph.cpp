// TfjsGraph: parsing model.json, reading and dequantising the weight shards, and running the
// nodes a fetch needs in dependency order.
#include "engine/pose/tfjs_graph.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <unordered_map>

#include "engine/pose/tfjs_internal.h"

namespace grove::pose {

namespace fs = std::filesystem;
using nlohmann::json;
using tfjs::Node;

int64_t NdArray::numel() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

void set_torch_threads(int n) {
  if (n > 0) torch::set_num_threads(n);
}

namespace tfjs {

namespace {
const json* attr_node(const Node& n, const std::string& key) {
  if (!n.attr.is_object()) return nullptr;
  auto it = n.attr.find(key);
  return it == n.attr.end() ? nullptr : &*it;
}

std::string b64decode(const std::string& in) {
  static const std::string chars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  // Unsigned: only the low 14 bits are ever read, and the shift may carry the older ones out
  // (a signed int overflowed on long attributes: UB that UBSan reported).
  uint32_t val = 0;
  int bits = -8;
  for (char c : in) {
    size_t p = chars.find(c);
    if (p == std::string::npos) break;
    val = (val << 6) | static_cast<uint32_t>(p);
    bits += 6;
    if (bits >= 0) {
      out.push_back(static_cast<char>((val >> bits) & 0xFF));
      bits -= 8;
    }
  }
  return out;
}

int64_t json_int(const json& j) { return j.is_string() ? std::stoll(j.get<std::string>()) : j.get<int64_t>(); }
}  // namespace

// TFJS attributes: {"s": base64}, {"i": "7"}, {"f": 0.5}, {"b": true}, {"type": "DT_FLOAT"},
// {"list": {"i": [...], "s": [...]}}.
std::string attr_s(const Node& n, const std::string& key, const std::string& fallback) {
  const json* a = attr_node(n, key);
  return a && a->contains("s") ? b64decode((*a)["s"].get<std::string>()) : fallback;
}
int64_t attr_i(const Node& n, const std::string& key, int64_t fallback) {
  const json* a = attr_node(n, key);
  return a && a->contains("i") ? json_int((*a)["i"]) : fallback;
}
double attr_f(const Node& n, const std::string& key, double fallback) {
  const json* a = attr_node(n, key);
  return a && a->contains("f") ? (*a)["f"].get<double>() : fallback;
}
bool attr_b(const Node& n, const std::string& key, bool fallback) {
  const json* a = attr_node(n, key);
  return a && a->contains("b") ? (*a)["b"].get<bool>() : fallback;
}
std::vector<int64_t> attr_ilist(const Node& n, const std::string& key) {
  std::vector<int64_t> out;
  const json* a = attr_node(n, key);
  if (a && a->contains("list") && (*a)["list"].contains("i"))
    for (const json& v : (*a)["list"]["i"]) out.push_back(json_int(v));
  return out;
}
std::vector<std::string> attr_slist(const Node& n, const std::string& key) {
  std::vector<std::string> out;
  const json* a = attr_node(n, key);
  if (a && a->contains("list") && (*a)["list"].contains("s"))
    for (const json& v : (*a)["list"]["s"]) out.push_back(b64decode(v.get<std::string>()));
  return out;
}
std::string attr_type(const Node& n, const std::string& key, const std::string& fallback) {
  const json* a = attr_node(n, key);
  return a && a->contains("type") ? (*a)["type"].get<std::string>() : fallback;
}

}  // namespace tfjs

struct TfjsGraph::Impl {
  std::string path;
  std::vector<Node> nodes;
  std::unordered_map<std::string, int> index;           // node name -> position
  std::unordered_map<int, torch::Tensor> constants;      // Const nodes
  std::vector<std::vector<std::pair<int, int>>> refs;    // per node: (producer, output index)
  std::vector<TfjsSignature> inputs, outputs;

  std::pair<int, int> resolve(const std::string& ref, const std::string& where) const {
    std::string name = ref;
    int out = 0;
    const size_t colon = ref.rfind(':');
    if (colon != std::string::npos && colon + 1 < ref.size() &&
        std::all_of(ref.begin() + colon + 1, ref.end(), ::isdigit)) {
      name = ref.substr(0, colon);
      out = std::stoi(ref.substr(colon + 1));
    }
    auto it = index.find(name);
    if (it == index.end()) throw TfjsError(path + ": " + where + " refers to unknown node '" + ref + "'");
    return {it->second, out};
  }
};

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw TfjsError("cannot read '" + p.string() + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<int64_t> shape_of(const json& j) {
  std::vector<int64_t> s;
  for (const json& d : j) s.push_back(d.get<int64_t>());
  return s;
}

// Reads the weight entries of every manifest group from its shards (concatenated in order),
// dequantising float16 / uint8 / uint16 to float32.
std::unordered_map<std::string, torch::Tensor> read_weights(const json& manifest, const fs::path& dir,
                                                            const std::string& where) {
  std::unordered_map<std::string, torch::Tensor> out;
  for (const json& group : manifest) {
    std::string data;
    for (const json& p : group.at("paths")) data += read_file(dir / p.get<std::string>());
    size_t off = 0;
    for (const json& w : group.at("weights")) {
      const std::string name = w.at("name");
      const std::string dtype = w.at("dtype");
      std::vector<int64_t> shape = shape_of(w.at("shape"));
      int64_t count = 1;
      for (int64_t d : shape) {
        if (d < 0) throw TfjsError(where + ": weight '" + name + "' has a negative dimension");
        count *= d;
      }
      std::string stored = dtype;
      double scale = 1, minv = 0;
      if (w.contains("quantization")) {
        const json& q = w["quantization"];
        stored = q.at("dtype");
        scale = q.value("scale", 1.0);
        minv = q.value("min", 0.0);
      }
      const size_t bytes_per = stored == "float16" || stored == "uint16" ? 2 : stored == "uint8" || stored == "bool" ? 1 : 4;
      if (stored != "float32" && stored != "int32" && stored != "float16" && stored != "uint16" && stored != "uint8" &&
          stored != "bool")
        throw TfjsError(where + ": weight '" + name + "' has unsupported dtype '" + stored + "'");
      const size_t n = static_cast<size_t>(count) * bytes_per;
      if (off + n > data.size())
        throw TfjsError(where + ": weight files are too short (" + std::to_string(data.size()) + " bytes) for '" + name +
                        "' at byte " + std::to_string(off) + " (+" + std::to_string(n) + ")");
      void* src = data.data() + off;
      torch::Tensor t;
      if (stored == "float32") {
        t = torch::from_blob(src, {count}, torch::kFloat).clone();
      } else if (stored == "int32") {
        t = torch::from_blob(src, {count}, torch::kInt).clone();
      } else if (stored == "float16") {
        t = torch::from_blob(src, {count}, torch::kHalf).to(torch::kFloat);
      } else if (stored == "bool") {
        t = torch::from_blob(src, {count}, torch::kUInt8).to(torch::kBool);
      } else {
        torch::Tensor raw = stored == "uint8" ? torch::from_blob(src, {count}, torch::kUInt8).to(torch::kFloat)
                                              : torch::from_blob(src, {count}, torch::kShort).to(torch::kInt).bitwise_and(0xFFFF).to(torch::kFloat);
        t = raw * scale + minv;
      }
      if (dtype == "int32" && t.scalar_type() != torch::kInt) t = t.round().to(torch::kInt);
      out[name] = t.reshape(shape);
      off += n;
    }
  }
  return out;
}

std::vector<TfjsSignature> signatures(const json& sig, const std::string& key) {
  std::vector<TfjsSignature> out;
  if (!sig.is_object() || !sig.contains(key)) return out;
  for (const auto& [k, v] : sig[key].items()) {
    TfjsSignature s;
    s.key = k;
    s.node_ref = v.value("name", k);
    s.dtype = v.value("dtype", "");
    if (v.contains("tensorShape") && v["tensorShape"].contains("dim"))
      for (const json& d : v["tensorShape"]["dim"]) s.shape.push_back(std::stoll(d.value("size", std::string("-1"))));
    out.push_back(s);
  }
  return out;
}

torch::Tensor to_torch(const NdArray& a, const std::string& where) {
  if (static_cast<int64_t>(a.is_int ? a.i.size() : a.f.size()) != a.numel())
    throw TfjsError(where + ": value count does not match the shape");
  if (a.is_int) return torch::from_blob(const_cast<int32_t*>(a.i.data()), a.shape, torch::kInt).clone();
  return torch::from_blob(const_cast<float*>(a.f.data()), a.shape, torch::kFloat).clone();
}

NdArray from_torch(const torch::Tensor& t0) {
  NdArray a;
  a.shape.assign(t0.sizes().begin(), t0.sizes().end());
  if (t0.is_floating_point()) {
    torch::Tensor t = t0.to(torch::kFloat).contiguous();
    a.f.assign(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  } else {
    torch::Tensor t = t0.to(torch::kInt).contiguous();
    a.is_int = true;
    a.i.assign(t.data_ptr<int32_t>(), t.data_ptr<int32_t>() + t.numel());
  }
  return a;
}

}  // namespace

TfjsGraph::TfjsGraph(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TfjsGraph::TfjsGraph(TfjsGraph&&) noexcept = default;
TfjsGraph& TfjsGraph::operator=(TfjsGraph&&) noexcept = default;
TfjsGraph::~TfjsGraph() = default;

TfjsGraph TfjsGraph::load(const std::string& model_json) {
  if (!fs::exists(model_json)) throw TfjsError("model file '" + model_json + "' does not exist");
  json j;
  try {
    j = json::parse(read_file(model_json));
  } catch (const json::exception& e) {
    throw TfjsError(model_json + ": not valid JSON (" + e.what() + ")");
  }
  auto impl = std::make_unique<Impl>();
  impl->path = model_json;
  try {
    if (j.value("format", "") != "graph-model")
      throw TfjsError(model_json + ": format '" + j.value("format", "") + "' is not a TFJS graph-model");
    const json& nodes = j.at("modelTopology").at("node");
    std::vector<std::string> unsupported;
    for (const json& jn : nodes) {
      Node n;
      n.name = jn.at("name");
      n.op = jn.at("op");
      if (jn.contains("input"))
        for (const json& r : jn["input"]) {
          const std::string ref = r.get<std::string>();
          if (!ref.empty() && ref[0] != '^') n.inputs.push_back(ref);
        }
      n.attr = jn.value("attr", json::object());
      if (n.op != "Const" && n.op != "Placeholder" && !tfjs::find_op(n.op) &&
          std::find(unsupported.begin(), unsupported.end(), n.op) == unsupported.end())
        unsupported.push_back(n.op);
      impl->index[n.name] = static_cast<int>(impl->nodes.size());
      impl->nodes.push_back(std::move(n));
    }
    if (!unsupported.empty()) {
      std::string list;
      for (const std::string& u : unsupported) list += (list.empty() ? "" : ", ") + u;
      throw TfjsError(model_json + ": unsupported TFJS ops: " + list);
    }
    auto weights = read_weights(j.at("weightsManifest"), fs::path(model_json).parent_path(), model_json);
    for (size_t k = 0; k < impl->nodes.size(); ++k) {
      const Node& n = impl->nodes[k];
      if (n.op != "Const") continue;
      auto it = weights.find(n.name);
      if (it == weights.end()) throw TfjsError(model_json + ": Const '" + n.name + "' has no weight in the manifest");
      impl->constants[static_cast<int>(k)] = it->second;
    }
    impl->refs.resize(impl->nodes.size());
    for (size_t k = 0; k < impl->nodes.size(); ++k)
      for (const std::string& r : impl->nodes[k].inputs)
        impl->refs[k].push_back(impl->resolve(r, "node '" + impl->nodes[k].name + "'"));
    // Convolution filters are constants: convert them to torch's layout once.
    for (size_t k = 0; k < impl->nodes.size(); ++k) {
      Node& n = impl->nodes[k];
      if (impl->refs[k].size() < 2) continue;
      auto c = impl->constants.find(impl->refs[k][1].first);
      if (c != impl->constants.end() && c->second.dim() == 4) {
        try {
          n.prepared_filter = tfjs::prepare_filter(n, c->second);
        } catch (const std::exception& e) {
          throw TfjsError(model_json + ": " + e.what());
        }
      }
    }
    impl->inputs = signatures(j.value("signature", json::object()), "inputs");
    impl->outputs = signatures(j.value("signature", json::object()), "outputs");
    if (impl->inputs.empty())
      for (const Node& n : impl->nodes)
        if (n.op == "Placeholder") impl->inputs.push_back({n.name, n.name, attr_type(n, "dtype"), {}});
    for (const TfjsSignature& s : impl->outputs) impl->resolve(s.node_ref, "signature output '" + s.key + "'");
  } catch (const json::exception& e) {
    throw TfjsError(model_json + ": malformed model.json (" + e.what() + ")");
  }
  return TfjsGraph(std::move(impl));
}

const std::vector<TfjsSignature>& TfjsGraph::inputs() const { return impl_->inputs; }
const std::vector<TfjsSignature>& TfjsGraph::outputs() const { return impl_->outputs; }
const std::string& TfjsGraph::path() const { return impl_->path; }

std::map<std::string, int> TfjsGraph::op_counts() const {
  std::map<std::string, int> c;
  for (const Node& n : impl_->nodes) c[n.op]++;
  return c;
}

std::map<std::string, NdArray> TfjsGraph::run(const std::map<std::string, NdArray>& feeds,
                                              const std::vector<std::string>& fetches,
                                              std::map<std::string, double>* op_ms) const {
  const Impl& g = *impl_;
  torch::NoGradGuard no_grad;
  std::vector<std::string> want = fetches;
  if (want.empty())
    for (const TfjsSignature& s : g.outputs) want.push_back(s.key);
  // Signature keys name their node ref.
  auto ref_of = [&](const std::string& key, const std::vector<TfjsSignature>& sigs) {
    for (const TfjsSignature& s : sigs)
      if (s.key == key) return s.node_ref;
    return key;
  };
  std::vector<std::vector<torch::Tensor>> values(g.nodes.size());
  std::vector<char> have(g.nodes.size(), 0);
  for (const auto& [key, arr] : feeds) {
    auto [k, out] = g.resolve(ref_of(key, g.inputs), "feed");
    const Node& n = g.nodes[k];
    if (n.op != "Placeholder") throw TfjsError(g.path + ": feed '" + key + "' is not a placeholder");
    for (const TfjsSignature& s : g.inputs)
      if (g.resolve(s.node_ref, "input").first == k && !s.shape.empty()) {
        bool ok = s.shape.size() == arr.shape.size();
        for (size_t d = 0; ok && d < s.shape.size(); ++d) ok = s.shape[d] < 0 || s.shape[d] == arr.shape[d];
        if (!ok) {
          std::string got, exp;
          for (int64_t d : arr.shape) got += std::to_string(d) + " ";
          for (int64_t d : s.shape) exp += std::to_string(d) + " ";
          throw TfjsError(g.path + ": input '" + key + "' has shape [ " + got + "], the model expects [ " + exp + "]");
        }
      }
    torch::Tensor t = to_torch(arr, g.path + ": input '" + key + "'");
    const std::string want_type = attr_type(n, "dtype");
    if (!want_type.empty()) t = t.to(tfjs::scalar_type_of(want_type));
    values[k] = {t};
    have[k] = 1;
  }
  // Depth-first evaluation of what the fetches need (iterative: graphs can be deep).
  std::function<void(int)> eval = [&](int root) {
    std::vector<std::pair<int, size_t>> stack = {{root, 0}};
    while (!stack.empty()) {
      auto& [k, next] = stack.back();
      if (have[k]) {
        stack.pop_back();
        continue;
      }
      const Node& n = g.nodes[k];
      if (n.op == "Const") {
        values[k] = {g.constants.at(k)};
        have[k] = 1;
        stack.pop_back();
        continue;
      }
      if (n.op == "Placeholder") throw TfjsError(g.path + ": placeholder '" + n.name + "' was not fed");
      if (next < g.refs[k].size()) {
        const int dep = g.refs[k][next++].first;
        if (!have[dep]) stack.push_back({dep, 0});
        continue;
      }
      std::vector<torch::Tensor> args;
      for (const auto& [p, o] : g.refs[k]) {
        if (o >= static_cast<int>(values[p].size()))
          throw TfjsError(g.path + ": node '" + n.name + "' wants output " + std::to_string(o) + " of '" +
                          g.nodes[p].name + "', which has " + std::to_string(values[p].size()));
        args.push_back(values[p][o]);
      }
      try {
        const auto t0 = std::chrono::steady_clock::now();
        values[k] = (*tfjs::find_op(n.op))(n, args);
        if (op_ms) (*op_ms)[n.op] += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      } catch (const std::exception& e) {
        std::string shapes;
        for (const torch::Tensor& a : args) {
          std::ostringstream ss;
          ss << a.sizes();
          shapes += (shapes.empty() ? "" : ", ") + ss.str();
        }
        throw TfjsError(g.path + ": node '" + n.name + "' (" + n.op + ", inputs " + shapes + ") failed: " + e.what());
      }
      have[k] = 1;
      stack.pop_back();
    }
  };
  std::map<std::string, NdArray> out;
  for (const std::string& w : want) {
    auto [k, o] = g.resolve(ref_of(w, g.outputs), "fetch");
    eval(k);
    if (o >= static_cast<int>(values[k].size())) throw TfjsError(g.path + ": fetch '" + w + "' has no such output");
    out[w] = from_torch(values[k][o]);
  }
  return out;
}

}  // namespace grove::pose
