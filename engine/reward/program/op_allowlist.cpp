#include "engine/reward/program/op_allowlist.h"

#include <torch/csrc/jit/api/compilation_unit.h>
#include <torch/csrc/jit/api/function_impl.h>
#include <torch/csrc/jit/ir/ir.h>

#include <set>

namespace grove::reward {

namespace {

// Control flow and containers (prim::), without printing, forking, attributes or guards.
const std::set<std::string>& prim_ops() {
  static const std::set<std::string> s{
      "Constant", "If", "Loop", "Return", "ListConstruct", "ListUnpack", "TupleConstruct", "TupleUnpack",
      "TupleIndex", "TupleSlice", "DictConstruct", "RaiseException", "Uninitialized", "unchecked_cast",
      "isinstance", "NumToTensor", "device", "dtype", "layout", "shape", "min", "max", "abs", "CallFunction",
      "is_cuda", "is_cpu", "requires_grad", "AutogradZero", "AutogradAnyNonZero", "AutogradAdd", "grad",
      "data", "type", "StringIndex", "rangelist", "EnumName", "EnumValue", "ConstantChunk", "BroadcastSizes",
      "ChunkSizes", "SumToSize", "ListIndex", "Param", "MMTreeReduce", "MMBatchSide", "Guard", "TypeCheck"};
  return s;
}

// Pure tensor and scalar math, indexing, shapes, CPU creation, list/dict/str helpers (aten::).
const std::set<std::string>& aten_ops() {
  static const std::set<std::string> s{
      // elementwise math
      "abs", "absolute", "acos", "acosh", "add", "addcdiv", "addcmul", "angle", "arccos", "arccosh", "arcsin",
      "arcsinh", "arctan", "arctan2", "arctanh", "asin", "asinh", "atan", "atan2", "atanh", "ceil", "clamp",
      "clamp_max", "clamp_min", "clip", "copysign", "cos", "cosh", "deg2rad", "div", "divide", "erf", "erfc",
      "exp", "exp2", "expm1", "float_power", "floor", "floor_divide", "floordiv", "fmod", "frac", "heaviside",
      "hypot", "lerp", "lgamma", "log", "log10", "log1p", "log2", "logaddexp", "logit", "mul", "multiply",
      "nan_to_num", "neg", "negative", "pow", "rad2deg", "reciprocal", "remainder", "round", "rsqrt", "sign",
      "sgn", "signbit", "sin", "sinc", "sinh", "sqrt", "square", "sub", "subtract", "rsub", "tan", "tanh",
      "true_divide", "trunc", "fix", "xlogy", "sigmoid", "relu", "relu6", "elu", "selu", "celu", "gelu",
      "silu", "mish", "softplus", "softsign", "hardtanh", "hardsigmoid", "hardswish", "leaky_relu",
      "threshold", "log_sigmoid", "tanhshrink", "softshrink", "hardshrink", "fill", "zero", "copy",
      // comparison and logic
      "eq", "ne", "lt", "le", "gt", "ge", "greater", "greater_equal", "less", "less_equal", "not_equal",
      "equal", "isclose", "allclose", "isfinite", "isinf", "isnan", "isneginf", "isposinf", "logical_and",
      "logical_not", "logical_or", "logical_xor", "bitwise_and", "bitwise_not", "bitwise_or", "bitwise_xor",
      "where", "maximum", "minimum", "fmax", "fmin", "__and__", "__or__", "__xor__", "__not__", "__is__",
      "__isnot__", "__contains__", "__iand__", "__ior__", "__ixor__", "__lshift__", "__rshift__",
      // reductions
      "all", "any", "amax", "amin", "aminmax", "argmax", "argmin", "count_nonzero", "cummax", "cummin",
      "cumprod", "cumsum", "logcumsumexp", "logsumexp", "max", "mean", "median", "nanmean", "nanmedian",
      "nansum", "min", "mode", "norm", "frobenius_norm", "linalg_norm", "linalg_vector_norm",
      "linalg_matrix_norm", "prod", "std", "std_mean", "sum", "var", "var_mean", "dist", "cdist",
      "cosine_similarity", "pairwise_distance", "softmax", "log_softmax", "sort", "argsort", "topk", "kthvalue",
      "quantile", "nanquantile", "renorm", "normalize",
      // linear algebra
      "bmm", "cross", "linalg_cross", "diag", "diag_embed", "diagonal", "dot", "einsum", "inner", "matmul",
      "mm", "mv", "outer", "ger", "tensordot", "trace", "tril", "triu", "addmm", "addmv", "baddbmm", "vdot",
      "kron", "det", "linalg_det", "inverse", "linalg_inv", "linalg_solve", "cholesky",
      // shape, indexing, views
      "broadcast_tensors", "broadcast_to", "cat", "concat", "concatenate", "chunk", "clone", "contiguous",
      "detach", "diff", "dim", "dstack", "expand", "expand_as", "flatten", "flip", "fliplr", "flipud",
      "gather", "hstack", "index", "index_select", "index_put", "index_fill", "index_add", "index_copy",
      "masked_fill", "masked_select", "masked_scatter", "movedim", "moveaxis", "narrow", "nonzero", "numel",
      "permute", "repeat", "repeat_interleave", "reshape", "reshape_as", "roll", "rot90", "scatter",
      "scatter_add", "scatter_reduce", "select", "size", "slice", "split", "split_with_sizes", "squeeze",
      "stack", "swapaxes", "swapdims", "t", "take", "take_along_dim", "tile", "transpose", "unbind",
      "unflatten", "unsqueeze", "view", "view_as", "vstack", "column_stack", "row_stack", "atleast_1d",
      "atleast_2d", "atleast_3d", "unique", "unique_consecutive", "bucketize", "searchsorted", "histc",
      "bincount", "mT", "T", "H", "mH", "adjoint", "type_as", "to", "cpu", "numpy_T", "stride", "is_contiguous",
      "is_floating_point", "element_size", "real", "imag", "conj", "resolve_conj", "resolve_neg",
      // creation (on the CPU: see the Device rule)
      "arange", "empty", "empty_like", "eye", "full", "full_like", "linspace", "logspace", "ones",
      "ones_like", "rand", "rand_like", "randint", "randint_like", "randn", "randn_like", "normal", "uniform",
      "bernoulli", "multinomial", "randperm", "tensor", "as_tensor", "scalar_tensor", "zeros", "zeros_like",
      "new_empty", "new_full", "new_ones", "new_zeros", "new_tensor", "meshgrid", "cartesian_prod",
      "polar", "complex", "result_type", "can_cast", "promote_types",
      // scalars, conversions
      "Float", "Int", "Bool", "Complex", "ScalarImplicit", "FloatImplicit", "IntImplicit", "ComplexImplicit",
      "item", "tolist", "sqrt", "floor", "ceil", "__round_to_zero_floordiv", "mathremainder", "gcd",
      "factorial", "isfinite", "__range_length", "__derive_index", "__getitem__", "__setitem__", "_set_item",
      "len", "append", "extend", "insert", "pop", "remove", "clear", "reverse", "index", "count", "copy",
      "sorted", "list", "dict", "keys", "values", "items", "get", "setdefault", "update", "popitem",
      "format", "str", "join", "split", "strip", "lower", "upper", "startswith", "endswith", "replace",
      "find", "__upsample", "_assert", "_assert_async", "dim", "__interpolate", "numel", "_infer_size",
      "_size_if_not_equal", "_shape_as_tensor", "_unwrap_optional", "detach", "is_nonzero", "sym_size",
      "lt", "ord", "chr", "hex", "oct", "bin", "divmod", "__bool__", "__int__", "__float__", "_dim_arange",
      "fill_diagonal", "_cast_Float", "_to_copy", "alias", "requires_grad_", "one_hot", "pad",
      "constant_pad_nd", "relu", "dropout", "batch_norm", "layer_norm", "group_norm", "instance_norm",
      "linear", "conv1d", "conv2d", "avg_pool1d", "max_pool1d", "cosh"};
  return s;
}

// Words for the ops LLM code reaches for most that are refused on purpose.
std::string why_refused(const std::string& ns, const std::string& name) {
  if (ns == "prim" && name == "Print") return "print() writes to the terminal; return values instead";
  if (name == "save" || name == "load") return "file access (torch.save / torch.load) is not allowed in a reward";
  if (name == "warn") return "warnings write to the terminal; return values instead";
  if (name == "fork" || name == "wait" || name == "awaitable" || name == "awaitable_wait")
    return "asynchronous tasks (torch.jit.fork / wait) are not allowed in a reward";
  if (ns != "aten" && ns != "prim")
    return "custom or extension op namespace '" + ns + "' (torch.ops.*) is not allowed in a reward";
  return "not on the op allow-list (tensor math, indexing, control flow, CPU tensor creation)";
}

int node_line(const torch::jit::Node* n) {
  const torch::jit::SourceRange r = n->sourceRange();
  const auto src = r.source();
  if (!src) return 0;
  return static_cast<int>(src->lineno_for_offset(r.start())) + 1;
}

// A Device input must be an input tensor's own `.device` (prim::device), or None.
bool device_input_ok(const torch::jit::Value* v) {
  const torch::jit::Node* p = v->node();
  if (p->kind() == c10::prim::device) return true;
  if (p->kind() == c10::prim::Constant) {
    if (v->type()->kind() == c10::TypeKind::NoneType) return true;
    auto iv = torch::jit::toIValue(v);
    if (iv && iv->isNone()) return true;
    if (iv && iv->isDevice()) return iv->toDevice().is_cpu();
    if (iv && iv->isString()) return iv->toStringRef() == "cpu";
  }
  return false;
}

bool is_device_type(const c10::TypePtr& t) {
  if (t->kind() == c10::TypeKind::DeviceObjType) return true;
  if (auto o = t->cast<c10::OptionalType>()) return o->getElementType()->kind() == c10::TypeKind::DeviceObjType;
  return false;
}

OpViolation check_block(const torch::jit::Block* b) {
  for (const torch::jit::Node* n : b->nodes()) {
    const std::string q = n->kind().toQualString();
    const std::string ns = q.substr(0, q.find("::"));
    if (!op_allowed(q)) {
      OpViolation v;
      v.found = true;
      v.op = q;
      v.line = node_line(n);
      v.why = why_refused(ns, n->kind().toUnqualString());
      return v;
    }
    for (const torch::jit::Value* in : n->inputs())
      if (is_device_type(in->type()) && !device_input_ok(in)) {
        OpViolation v;
        v.found = true;
        v.op = q;
        v.line = node_line(n);
        v.why = "a device other than the CPU (use an input's .device, e.g. body_pos.device)";
        return v;
      }
    for (const torch::jit::Block* sub : n->blocks()) {
      OpViolation v = check_block(sub);
      if (v.found) return v;
    }
  }
  return {};
}

}  // namespace

bool op_allowed(const std::string& q) {
  const size_t sep = q.find("::");
  if (sep == std::string::npos) return false;
  const std::string ns = q.substr(0, sep);
  std::string name = q.substr(sep + 2);
  if (ns == "prim") return prim_ops().count(name) > 0;
  if (ns != "aten") return false;
  if (aten_ops().count(name)) return true;
  // In-place forms: add_ follows add (inputs are copies in the sandbox, so writing them is harmless).
  if (name.size() > 1 && name.back() == '_' && name.front() != '_') {
    name.pop_back();
    return aten_ops().count(name) > 0;
  }
  return false;
}

OpViolation find_disallowed_op(const torch::jit::CompilationUnit& cu) {
  for (torch::jit::Function* f : cu.get_functions()) {
    const torch::jit::GraphFunction& gf = torch::jit::toGraphFunction(*f);
    OpViolation v = check_block(gf.graph()->block());
    if (v.found) return v;
  }
  return {};
}

}  // namespace grove::reward
