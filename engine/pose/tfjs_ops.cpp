// The TFJS op table: each TensorFlow op as one LibTorch call (or a short composition), with
// TensorFlow's semantics: NHWC activations, HWIO filters, SAME padding split asymmetrically
// (the extra row/column goes after), int32 indices.
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "engine/pose/tfjs_internal.h"

namespace grove::pose::tfjs {

namespace {

using torch::Tensor;
using Tensors = std::vector<Tensor>;
namespace F = torch::nn::functional;
namespace idx = torch::indexing;

[[noreturn]] void fail(const Node& n, const std::string& what) {
  throw std::invalid_argument(n.op + " '" + n.name + "': " + what);
}

const Tensor& in(const Node& n, const Tensors& x, size_t k) {
  if (k >= x.size()) fail(n, "needs input " + std::to_string(k) + ", has " + std::to_string(x.size()));
  return x[k];
}

std::vector<int64_t> to_ints(const Tensor& t) {
  Tensor c = t.to(torch::kLong).contiguous().flatten();
  return std::vector<int64_t>(c.data_ptr<int64_t>(), c.data_ptr<int64_t>() + c.numel());
}

int64_t scalar_int(const Tensor& t) { return t.to(torch::kLong).flatten()[0].item<int64_t>(); }

int64_t norm_axis(int64_t a, int64_t rank) { return a < 0 ? a + rank : a; }

// TensorFlow SAME: out = ceil(in / stride), total padding split with the extra after.
std::pair<int64_t, int64_t> same_pad(int64_t size, int64_t k, int64_t s, int64_t d) {
  const int64_t out = (size + s - 1) / s;
  const int64_t eff = (k - 1) * d + 1;
  const int64_t total = std::max<int64_t>((out - 1) * s + eff - size, 0);
  return {total / 2, total - total / 2};
}

struct Window {
  int64_t sh = 1, sw = 1, dh = 1, dw = 1;
  int64_t top = 0, bottom = 0, left = 0, right = 0;
};

// Strides, dilations and padding of a conv/pool node over an NHWC input.
Window window_of(const Node& n, const Tensor& x, int64_t kh, int64_t kw, bool pool) {
  if (attr_s(n, "data_format", "NHWC") != "NHWC") fail(n, "data_format " + attr_s(n, "data_format") + " unsupported");
  Window w;
  std::vector<int64_t> st = attr_ilist(n, "strides");
  if (st.size() == 4) w.sh = st[1], w.sw = st[2];
  std::vector<int64_t> dl = attr_ilist(n, "dilations");
  if (dl.size() == 4) w.dh = dl[1], w.dw = dl[2];
  (void)pool;
  const std::string pad = attr_s(n, "padding", "VALID");
  if (pad == "SAME") {
    std::tie(w.top, w.bottom) = same_pad(x.size(1), kh, w.sh, w.dh);
    std::tie(w.left, w.right) = same_pad(x.size(2), kw, w.sw, w.dw);
  } else if (pad == "EXPLICIT") {
    std::vector<int64_t> e = attr_ilist(n, "explicit_paddings");
    if (e.size() != 8) fail(n, "EXPLICIT padding needs 8 explicit_paddings");
    w.top = e[2], w.bottom = e[3], w.left = e[4], w.right = e[5];
  } else if (pad != "VALID") {
    fail(n, "padding '" + pad + "' unsupported");
  }
  return w;
}

// NHWC in/out; the NCHW view is channels-last in memory, so no copies are made.
Tensor conv_nhwc(const Node& n, const Tensor& x, const Tensor& w_oihw, const Tensor& bias, int64_t groups,
                 int64_t kh, int64_t kw) {
  if (x.dim() != 4) fail(n, "input must be 4-D NHWC, got " + std::to_string(x.dim()) + "-D");
  Window win = window_of(n, x, kh, kw, false);
  Tensor xc = x.permute({0, 3, 1, 2});
  std::vector<int64_t> pad = {0, 0};
  if (win.top == win.bottom && win.left == win.right) {
    pad = {win.top, win.left};
  } else {
    xc = torch::constant_pad_nd(xc, {win.left, win.right, win.top, win.bottom}, 0.0);
  }
  Tensor y = torch::conv2d(xc, w_oihw, bias, {win.sh, win.sw}, pad, {win.dh, win.dw}, groups);
  return y.permute({0, 2, 3, 1});
}

// The ops TFJS fuses after a convolution; the bias itself already went into the conv call.
// A Prelu's alpha is the input after the bias (or after the filter when there is no bias).
Tensor apply_fused(const Node& n, Tensor y, const Tensors& x) {
  bool has_bias = false;
  for (const std::string& o : attr_slist(n, "fused_ops")) {
    if (o == "BiasAdd") has_bias = true;
    else if (o == "Relu") y = torch::relu(y);
    else if (o == "Relu6") y = torch::clamp(y, 0.0, 6.0);
    else if (o == "Elu") y = torch::elu(y);
    else if (o == "Sigmoid") y = torch::sigmoid(y);
    else if (o == "LeakyRelu") y = torch::leaky_relu(y, attr_f(n, "leakyrelu_alpha", 0.2));
    else if (o == "Prelu") y = torch::where(y >= 0, y, y * in(n, x, has_bias ? 3 : 2));
    else fail(n, "fused op '" + o + "' unsupported");
  }
  return y;
}

Tensor bias_of(const Node& n, const Tensors& x) {
  for (const std::string& op : attr_slist(n, "fused_ops"))
    if (op == "BiasAdd") return in(n, x, 2);
  return {};
}

bool is_pointwise(const Node& n, const Tensor& f) {
  if (f.size(0) != 1 || f.size(1) != 1) return false;
  std::vector<int64_t> st = attr_ilist(n, "strides"), dl = attr_ilist(n, "dilations");
  for (int64_t v : st) if (v != 1) return false;
  for (int64_t v : dl) if (v != 1) return false;
  return attr_s(n, "data_format", "NHWC") == "NHWC";
}

Tensor conv2d_op(const Node& n, const Tensors& x) {
  const Tensor& f = in(n, x, 1);  // HWIO
  if (f.dim() != 4) fail(n, "filter must be 4-D");
  const Tensor& v = in(n, x, 0);
  if (v.dim() != 4) fail(n, "input must be 4-D NHWC, got " + std::to_string(v.dim()) + "-D");
  if (v.size(3) != f.size(2))
    fail(n, "input has " + std::to_string(v.size(3)) + " channels, filter expects " + std::to_string(f.size(2)));
  const bool fused = n.op == "_FusedConv2D";
  const Tensor bias = fused ? bias_of(n, x) : Tensor();
  Tensor y;
  if (is_pointwise(n, f)) {
    // A 1x1 convolution over NHWC is one GEMM: [N*H*W, C] x [C, O] (MobileNet's most common op).
    Tensor x2 = v.contiguous().view({-1, f.size(2)});
    Tensor w2 = f.view({f.size(2), f.size(3)});
    y = bias.defined() ? torch::addmm(bias, x2, w2) : torch::mm(x2, w2);
    y = y.view({v.size(0), v.size(1), v.size(2), f.size(3)});
  } else {
    Tensor w = n.prepared_filter.defined() ? n.prepared_filter : prepare_filter(n, f);
    y = conv_nhwc(n, v, w, bias, 1, f.size(0), f.size(1));
  }
  return fused ? apply_fused(n, y, x) : y;
}

Tensor depthwise_op(const Node& n, const Tensors& x) {
  const Tensor& f = in(n, x, 1);  // [kh, kw, in, multiplier]
  if (f.dim() != 4) fail(n, "filter must be 4-D");
  if (in(n, x, 0).dim() == 4 && in(n, x, 0).size(3) != f.size(2))
    fail(n, "input has " + std::to_string(in(n, x, 0).size(3)) + " channels, filter expects " + std::to_string(f.size(2)));
  Tensor w = n.prepared_filter.defined() ? n.prepared_filter : prepare_filter(n, f);
  const bool fused = n.op == "FusedDepthwiseConv2dNative";
  Tensor y = conv_nhwc(n, in(n, x, 0), w, fused ? bias_of(n, x) : Tensor(), f.size(2), f.size(0), f.size(1));
  return fused ? apply_fused(n, y, x) : y;
}

Tensor max_pool_op(const Node& n, const Tensors& x) {
  std::vector<int64_t> k = attr_ilist(n, "ksize");
  if (k.size() != 4) fail(n, "ksize must have 4 entries");
  const Tensor& v = in(n, x, 0);
  Window win = window_of(n, v, k[1], k[2], true);
  Tensor xc = v.permute({0, 3, 1, 2});
  // TensorFlow pads pooling windows with -inf (padding never wins).
  if (win.top || win.bottom || win.left || win.right)
    xc = torch::constant_pad_nd(xc, {win.left, win.right, win.top, win.bottom},
                                -std::numeric_limits<double>::infinity());
  Tensor y = torch::max_pool2d(xc, {k[1], k[2]}, {win.sh, win.sw});
  return y.permute({0, 2, 3, 1});
}

Tensor avg_pool_op(const Node& n, const Tensors& x) {
  std::vector<int64_t> k = attr_ilist(n, "ksize");
  if (k.size() != 4) fail(n, "ksize must have 4 entries");
  const Tensor& v = in(n, x, 0);
  Window win = window_of(n, v, k[1], k[2], true);
  Tensor xc = v.permute({0, 3, 1, 2});
  // SAME average pooling divides by the number of real (unpadded) cells in each window.
  Tensor ones = torch::ones({1, 1, v.size(1), v.size(2)}, v.options());
  auto pad = [&](const Tensor& t) {
    return torch::constant_pad_nd(t, {win.left, win.right, win.top, win.bottom}, 0.0);
  };
  Tensor sum = torch::avg_pool2d(pad(xc), {k[1], k[2]}, {win.sh, win.sw}) * double(k[1] * k[2]);
  Tensor cnt = torch::avg_pool2d(pad(ones), {k[1], k[2]}, {win.sh, win.sw}) * double(k[1] * k[2]);
  return (sum / cnt).permute({0, 2, 3, 1});
}

// One axis of TensorFlow's resize: source coordinate per output index.
struct Axis {
  Tensor lo, hi, frac;
};
Axis resize_axis(int64_t in_size, int64_t out_size, bool align, bool half) {
  const double scale = (align && out_size > 1) ? double(in_size - 1) / double(out_size - 1)
                                                : double(in_size) / double(out_size);
  std::vector<int64_t> lo(out_size), hi(out_size);
  std::vector<float> fr(out_size);
  for (int64_t o = 0; o < out_size; ++o) {
    const double src = half ? (o + 0.5) * scale - 0.5 : o * scale;
    const double fl = std::floor(src);
    lo[o] = std::max<int64_t>(0, static_cast<int64_t>(fl));
    hi[o] = std::min<int64_t>(in_size - 1, static_cast<int64_t>(std::ceil(src)));
    fr[o] = static_cast<float>(src - fl);
  }
  Axis a;
  a.lo = torch::tensor(lo, torch::kLong);
  a.hi = torch::tensor(hi, torch::kLong);
  a.frac = torch::tensor(fr, torch::kFloat);
  return a;
}

Tensor resize_bilinear_op(const Node& n, const Tensors& x) {
  const Tensor& v0 = in(n, x, 0);
  if (v0.dim() != 4) fail(n, "input must be 4-D");
  std::vector<int64_t> size = to_ints(in(n, x, 1));
  if (size.size() != 2 || size[0] <= 0 || size[1] <= 0) fail(n, "size must be 2 positive ints");
  const bool align = attr_b(n, "align_corners"), half = attr_b(n, "half_pixel_centers");
  Tensor v = v0.to(torch::kFloat);
  Axis ay = resize_axis(v.size(1), size[0], align, half), ax = resize_axis(v.size(2), size[1], align, half);
  // x first, then y, as TensorFlow's kernel does.
  auto along_x = [&](const Tensor& rows) {
    Tensor l = rows.index_select(2, ax.lo), r = rows.index_select(2, ax.hi);
    return l + (r - l) * ax.frac.view({1, 1, -1, 1});
  };
  Tensor top = along_x(v.index_select(1, ay.lo)), bot = along_x(v.index_select(1, ay.hi));
  return top + (bot - top) * ay.frac.view({1, -1, 1, 1});
}

Tensor resize_nearest_op(const Node& n, const Tensors& x) {
  const Tensor& v = in(n, x, 0);
  std::vector<int64_t> size = to_ints(in(n, x, 1));
  if (v.dim() != 4 || size.size() != 2) fail(n, "needs a 4-D input and 2 sizes");
  const bool align = attr_b(n, "align_corners"), half = attr_b(n, "half_pixel_centers");
  auto axis = [&](int64_t in_size, int64_t out_size) {
    const double scale = (align && out_size > 1) ? double(in_size - 1) / double(out_size - 1)
                                                  : double(in_size) / double(out_size);
    std::vector<int64_t> ix(out_size);
    for (int64_t o = 0; o < out_size; ++o) {
      const double src = half ? (o + 0.5) * scale : o * scale;
      int64_t i = align ? static_cast<int64_t>(std::round(src)) : static_cast<int64_t>(std::floor(src));
      ix[o] = std::min<int64_t>(in_size - 1, std::max<int64_t>(0, i));
    }
    return torch::tensor(ix, torch::kLong);
  };
  return v.index_select(1, axis(v.size(1), size[0])).index_select(2, axis(v.size(2), size[1]));
}

Tensor strided_slice_op(const Node& n, const Tensors& x) {
  const Tensor& v = in(n, x, 0);
  std::vector<int64_t> b = to_ints(in(n, x, 1)), e = to_ints(in(n, x, 2)), s = to_ints(in(n, x, 3));
  if (b.size() != e.size() || b.size() != s.size()) fail(n, "begin/end/strides lengths differ");
  const int64_t bm = attr_i(n, "begin_mask"), em = attr_i(n, "end_mask"), elm = attr_i(n, "ellipsis_mask"),
                nm = attr_i(n, "new_axis_mask"), sm = attr_i(n, "shrink_axis_mask");
  if (b.size() > 63) fail(n, "more than 63 dimensions");  // the masks are bit sets of an int64
  // Reserved so that the vector never moves its elements: LibTorch's TensorIndex leaves its bool
  // member uninitialised unless it holds a bool, and its defaulted move reads it (UBSan: invalid
  // bool load when the vector grew).
  std::vector<idx::TensorIndex> ix;
  ix.reserve(b.size());
  for (size_t k = 0; k < b.size(); ++k) {
    const int64_t bit = int64_t(1) << k;
    if (elm & bit) {
      ix.emplace_back(idx::Ellipsis);
    } else if (nm & bit) {
      ix.emplace_back(idx::None);
    } else if (sm & bit) {
      ix.emplace_back(b[k]);
    } else {
      if (s[k] <= 0) fail(n, "non-positive strides unsupported");
      ix.emplace_back(idx::Slice((bm & bit) ? c10::optional<int64_t>() : c10::optional<int64_t>(b[k]),
                                 (em & bit) ? c10::optional<int64_t>() : c10::optional<int64_t>(e[k]), s[k]));
    }
  }
  return v.index(ix);
}

Tensor gather_nd_op(const Node& n, const Tensors& x) {
  const Tensor& p = in(n, x, 0);
  Tensor i = in(n, x, 1).to(torch::kLong);
  const int64_t k = i.size(-1);
  if (k > p.dim()) fail(n, "index depth exceeds params rank");
  // Linear index over the first k dimensions of params.
  std::vector<int64_t> stride(k, 1);
  for (int64_t d = k - 2; d >= 0; --d) stride[d] = stride[d + 1] * p.size(d + 1);
  Tensor lin = torch::zeros(i.sizes().slice(0, i.dim() - 1), torch::kLong);
  for (int64_t d = 0; d < k; ++d) {
    Tensor id = i.select(-1, d);
    if ((id < 0).any().item<bool>() || (id >= p.size(d)).any().item<bool>()) fail(n, "index out of range");
    lin = lin + id * stride[d];
  }
  std::vector<int64_t> flat_shape = {-1};
  for (int64_t d = k; d < p.dim(); ++d) flat_shape.push_back(p.size(d));
  Tensor flat = p.reshape(flat_shape).index_select(0, lin.flatten());
  std::vector<int64_t> out(i.sizes().begin(), i.sizes().end() - 1);
  for (int64_t d = k; d < p.dim(); ++d) out.push_back(p.size(d));
  return flat.reshape(out);
}

std::vector<int64_t> reduce_axes(const Node& n, const Tensor& v, const Tensor& a) {
  std::vector<int64_t> axes = to_ints(a);
  for (int64_t& d : axes) {
    d = norm_axis(d, v.dim());
    if (d < 0 || d >= v.dim()) fail(n, "axis out of range");
  }
  return axes;
}

template <typename Fn>
Tensor reduce(const Node& n, const Tensors& x, Fn fn) {
  const Tensor& v = in(n, x, 0);
  std::vector<int64_t> axes = reduce_axes(n, v, in(n, x, 1));
  if (axes.empty()) return v;
  return fn(v, axes, attr_b(n, "keep_dims"));
}

Tensor to_bool(const Tensor& t) { return t.scalar_type() == torch::kBool ? t : t.to(torch::kBool); }

std::map<std::string, OpFn> make_table() {
  std::map<std::string, OpFn> t;
  auto one = [&](const std::string& name, std::function<Tensor(const Node&, const Tensors&)> f) {
    t[name] = [f](const Node& n, const Tensors& x) { return Tensors{f(n, x)}; };
  };
  auto unary = [&](const std::string& name, std::function<Tensor(const Tensor&)> f) {
    one(name, [f](const Node& n, const Tensors& x) { return f(in(n, x, 0)); });
  };
  auto binary = [&](const std::string& name, std::function<Tensor(const Tensor&, const Tensor&)> f) {
    one(name, [f](const Node& n, const Tensors& x) { return f(in(n, x, 0), in(n, x, 1)); });
  };
  // Convolutions, pooling, resizing.
  one("Conv2D", conv2d_op);
  one("_FusedConv2D", conv2d_op);
  one("DepthwiseConv2dNative", depthwise_op);
  one("FusedDepthwiseConv2dNative", depthwise_op);
  one("MaxPool", max_pool_op);
  one("AvgPool", avg_pool_op);
  one("ResizeBilinear", resize_bilinear_op);
  one("ResizeNearestNeighbor", resize_nearest_op);
  // Elementwise.
  binary("AddV2", [](const Tensor& a, const Tensor& b) { return a + b; });
  binary("Add", [](const Tensor& a, const Tensor& b) { return a + b; });
  binary("BiasAdd", [](const Tensor& a, const Tensor& b) { return a + b; });
  binary("Sub", [](const Tensor& a, const Tensor& b) { return a - b; });
  binary("Mul", [](const Tensor& a, const Tensor& b) { return a * b; });
  binary("RealDiv", [](const Tensor& a, const Tensor& b) { return torch::div(a, b); });
  binary("Div", [](const Tensor& a, const Tensor& b) {
    return a.is_floating_point() ? torch::div(a, b) : torch::div(a, b, "trunc");
  });
  binary("FloorDiv", [](const Tensor& a, const Tensor& b) { return torch::div(a, b, "floor"); });
  binary("FloorMod", [](const Tensor& a, const Tensor& b) { return torch::remainder(a, b); });
  binary("SquaredDifference", [](const Tensor& a, const Tensor& b) { return (a - b) * (a - b); });
  binary("Maximum", [](const Tensor& a, const Tensor& b) { return torch::maximum(a, b); });
  binary("Minimum", [](const Tensor& a, const Tensor& b) { return torch::minimum(a, b); });
  binary("Pow", [](const Tensor& a, const Tensor& b) { return torch::pow(a, b); });
  binary("Less", [](const Tensor& a, const Tensor& b) { return a < b; });
  binary("LessEqual", [](const Tensor& a, const Tensor& b) { return a <= b; });
  binary("Greater", [](const Tensor& a, const Tensor& b) { return a > b; });
  binary("GreaterEqual", [](const Tensor& a, const Tensor& b) { return a >= b; });
  binary("Equal", [](const Tensor& a, const Tensor& b) { return a == b; });
  binary("NotEqual", [](const Tensor& a, const Tensor& b) { return a != b; });
  binary("LogicalAnd", [](const Tensor& a, const Tensor& b) { return torch::logical_and(a, b); });
  binary("LogicalOr", [](const Tensor& a, const Tensor& b) { return torch::logical_or(a, b); });
  unary("LogicalNot", [](const Tensor& a) { return torch::logical_not(a); });
  unary("Sqrt", [](const Tensor& a) { return torch::sqrt(a); });
  unary("Rsqrt", [](const Tensor& a) { return torch::rsqrt(a); });
  unary("Sigmoid", [](const Tensor& a) { return torch::sigmoid(a); });
  unary("Tanh", [](const Tensor& a) { return torch::tanh(a); });
  unary("Relu", [](const Tensor& a) { return torch::relu(a); });
  unary("Relu6", [](const Tensor& a) { return torch::clamp(a, 0.0, 6.0); });
  unary("Elu", [](const Tensor& a) { return torch::elu(a); });
  unary("Exp", [](const Tensor& a) { return torch::exp(a); });
  unary("Log", [](const Tensor& a) { return torch::log(a); });
  unary("Abs", [](const Tensor& a) { return torch::abs(a); });
  unary("Neg", [](const Tensor& a) { return torch::neg(a); });
  unary("Square", [](const Tensor& a) { return a * a; });
  unary("Reciprocal", [](const Tensor& a) { return torch::reciprocal(a); });
  unary("Floor", [](const Tensor& a) { return torch::floor(a); });
  unary("Ceil", [](const Tensor& a) { return torch::ceil(a); });
  unary("Round", [](const Tensor& a) { return torch::round(a); });
  unary("Identity", [](const Tensor& a) { return a; });
  unary("StopGradient", [](const Tensor& a) { return a; });
  one("LeakyRelu", [](const Node& n, const Tensors& x) { return torch::leaky_relu(in(n, x, 0), attr_f(n, "alpha", 0.2)); });
  one("Softmax", [](const Node& n, const Tensors& x) { return torch::softmax(in(n, x, 0), -1); });
  one("AddN", [](const Node& n, const Tensors& x) {
    if (x.empty()) fail(n, "no inputs");
    Tensor s = x[0];
    for (size_t k = 1; k < x.size(); ++k) s = s + x[k];
    return s;
  });
  one("Select", [](const Node& n, const Tensors& x) { return torch::where(to_bool(in(n, x, 0)), in(n, x, 1), in(n, x, 2)); });
  one("SelectV2", [](const Node& n, const Tensors& x) { return torch::where(to_bool(in(n, x, 0)), in(n, x, 1), in(n, x, 2)); });
  one("Cast", [](const Node& n, const Tensors& x) { return in(n, x, 0).to(scalar_type_of(attr_type(n, "DstT"))); });
  // Shapes and indexing.
  one("Reshape", [](const Node& n, const Tensors& x) { return in(n, x, 0).reshape(to_ints(in(n, x, 1))); });
  one("ExpandDims", [](const Node& n, const Tensors& x) {
    const Tensor& v = in(n, x, 0);
    return v.unsqueeze(norm_axis(scalar_int(in(n, x, 1)), v.dim() + 1));
  });
  one("Squeeze", [](const Node& n, const Tensors& x) {
    Tensor v = in(n, x, 0);
    std::vector<int64_t> dims = attr_ilist(n, "squeeze_dims");
    if (dims.empty()) return v.squeeze();
    for (int64_t& d : dims) d = norm_axis(d, v.dim());
    std::sort(dims.rbegin(), dims.rend());
    for (int64_t d : dims) {
      if (v.size(d) != 1) fail(n, "cannot squeeze dimension " + std::to_string(d) + " of size " + std::to_string(v.size(d)));
      v = v.squeeze(d);
    }
    return v;
  });
  one("Pack", [](const Node& n, const Tensors& x) {
    if (x.empty()) fail(n, "no inputs");
    return torch::stack(x, norm_axis(attr_i(n, "axis"), x[0].dim() + 1));
  });
  t["Unpack"] = [](const Node& n, const Tensors& x) {
    const Tensor& v = in(n, x, 0);
    std::vector<Tensor> parts = v.unbind(norm_axis(attr_i(n, "axis"), v.dim()));
    return parts;
  };
  one("ConcatV2", [](const Node& n, const Tensors& x) {
    if (x.size() < 2) fail(n, "needs values and an axis");
    Tensors vals(x.begin(), x.end() - 1);
    return torch::cat(vals, norm_axis(scalar_int(x.back()), vals[0].dim()));
  });
  one("ArgMax", [](const Node& n, const Tensors& x) {
    const Tensor& v = in(n, x, 0);
    Tensor r = torch::argmax(v, norm_axis(scalar_int(in(n, x, 1)), v.dim()));
    return attr_type(n, "output_type", "DT_INT64") == "DT_INT64" ? r : r.to(torch::kInt);
  });
  one("GatherNd", gather_nd_op);
  one("GatherV2", [](const Node& n, const Tensors& x) {
    const Tensor& v = in(n, x, 0);
    Tensor i = in(n, x, 1).to(torch::kLong);
    const int64_t axis = norm_axis(x.size() > 2 ? scalar_int(x[2]) : 0, v.dim());
    std::vector<int64_t> out(v.sizes().begin(), v.sizes().begin() + axis);
    for (int64_t s : i.sizes()) out.push_back(s);
    for (int64_t d = axis + 1; d < v.dim(); ++d) out.push_back(v.size(d));
    return v.index_select(axis, i.flatten()).reshape(out);
  });
  one("StridedSlice", strided_slice_op);
  one("Shape", [](const Node& n, const Tensors& x) {
    std::vector<int32_t> s;
    for (int64_t d : in(n, x, 0).sizes()) s.push_back(static_cast<int32_t>(d));
    return torch::tensor(s, torch::kInt);
  });
  one("Size", [](const Node& n, const Tensors& x) {
    return torch::tensor(static_cast<int32_t>(in(n, x, 0).numel()), torch::kInt);
  });
  one("Range", [](const Node& n, const Tensors& x) {
    const Tensor& s = in(n, x, 0);
    Tensor r = torch::arange(s.item(), in(n, x, 1).item(), in(n, x, 2).item(), torch::TensorOptions().dtype(s.scalar_type()));
    return r;
  });
  one("Tile", [](const Node& n, const Tensors& x) { return in(n, x, 0).repeat(to_ints(in(n, x, 1))); });
  one("Fill", [](const Node& n, const Tensors& x) {
    const Tensor& v = in(n, x, 1);
    return torch::full(to_ints(in(n, x, 0)), v.item(), torch::TensorOptions().dtype(v.scalar_type()));
  });
  one("Transpose", [](const Node& n, const Tensors& x) { return in(n, x, 0).permute(to_ints(in(n, x, 1))).contiguous(); });
  one("Pad", [](const Node& n, const Tensors& x) {
    std::vector<int64_t> p = to_ints(in(n, x, 1));
    const Tensor& v = in(n, x, 0);
    if (int64_t(p.size()) != 2 * v.dim()) fail(n, "paddings must be [rank, 2]");
    std::vector<int64_t> tp;  // torch: last dimension first
    for (int64_t d = v.dim() - 1; d >= 0; --d) tp.push_back(p[2 * d]), tp.push_back(p[2 * d + 1]);
    const double value = x.size() > 2 ? x[2].item<double>() : 0.0;
    return torch::constant_pad_nd(v, tp, value);
  });
  t["PadV2"] = t["Pad"];
  one("DepthToSpace", [](const Node& n, const Tensors& x) {
    const Tensor& v = in(n, x, 0);
    const int64_t bs = attr_i(n, "block_size");
    if (v.dim() != 4 || bs < 1 || v.size(3) % (bs * bs)) fail(n, "bad input or block_size");
    if (attr_s(n, "data_format", "NHWC") != "NHWC") fail(n, "only NHWC");
    const int64_t N = v.size(0), H = v.size(1), W = v.size(2), C = v.size(3) / (bs * bs);
    return v.reshape({N, H, W, bs, bs, C}).permute({0, 1, 3, 2, 4, 5}).reshape({N, H * bs, W * bs, C});
  });
  one("Sum", [](const Node& n, const Tensors& x) {
    return reduce(n, x, [](const Tensor& v, const std::vector<int64_t>& a, bool k) { return v.sum(a, k); });
  });
  one("Mean", [](const Node& n, const Tensors& x) {
    return reduce(n, x, [](const Tensor& v, const std::vector<int64_t>& a, bool k) { return v.mean(a, k); });
  });
  one("Max", [](const Node& n, const Tensors& x) {
    return reduce(n, x, [](const Tensor& v, const std::vector<int64_t>& a, bool k) { return torch::amax(v, a, k); });
  });
  one("Min", [](const Node& n, const Tensors& x) {
    return reduce(n, x, [](const Tensor& v, const std::vector<int64_t>& a, bool k) { return torch::amin(v, a, k); });
  });
  t["Split"] = [](const Node& n, const Tensors& x) {
    const Tensor& v = in(n, x, 1);
    const int64_t axis = norm_axis(scalar_int(in(n, x, 0)), v.dim());
    const int64_t num = attr_i(n, "num_split");
    if (num <= 0 || v.size(axis) % num) fail(n, "cannot split evenly");
    return v.split(v.size(axis) / num, axis);
  };
  t["SplitV"] = [](const Node& n, const Tensors& x) {
    const Tensor& v = in(n, x, 0);
    return v.split_with_sizes(to_ints(in(n, x, 1)), norm_axis(scalar_int(in(n, x, 2)), v.dim()));
  };
  t["TopKV2"] = [](const Node& n, const Tensors& x) {
    auto r = torch::topk(in(n, x, 0), scalar_int(in(n, x, 1)), -1, true, true);
    return Tensors{std::get<0>(r), std::get<1>(r).to(torch::kInt)};
  };
  one("MatMul", [](const Node& n, const Tensors& x) {
    Tensor a = in(n, x, 0), b = in(n, x, 1);
    if (attr_b(n, "transpose_a")) a = a.transpose(-1, -2);
    if (attr_b(n, "transpose_b")) b = b.transpose(-1, -2);
    return torch::matmul(a, b);
  });
  return t;
}

const std::map<std::string, OpFn>& table() {
  static const std::map<std::string, OpFn> t = make_table();
  return t;
}

}  // namespace

const OpFn* find_op(const std::string& op) {
  auto it = table().find(op);
  return it == table().end() ? nullptr : &it->second;
}

std::vector<std::string> supported_ops() {
  std::vector<std::string> names;
  for (const auto& [k, v] : table()) names.push_back(k);
  return names;
}

torch::Tensor prepare_filter(const Node& n, const torch::Tensor& f) {
  if (f.dim() != 4) fail(n, "filter must be 4-D");
  if (n.op == "Conv2D" || n.op == "_FusedConv2D")  // HWIO -> OIHW
    return f.permute({3, 2, 0, 1}).contiguous();
  if (n.op == "DepthwiseConv2dNative" || n.op == "FusedDepthwiseConv2dNative")  // [kh,kw,C,M] -> [C*M,1,kh,kw]
    return f.permute({2, 3, 0, 1}).reshape({f.size(2) * f.size(3), 1, f.size(0), f.size(1)}).contiguous();
  return {};
}

torch::ScalarType scalar_type_of(const std::string& t) {
  if (t == "DT_FLOAT") return torch::kFloat;
  if (t == "DT_INT32") return torch::kInt;
  if (t == "DT_INT64") return torch::kLong;
  if (t == "DT_BOOL") return torch::kBool;
  if (t == "DT_HALF") return torch::kFloat;  // computed in float32, as tfjs does
  throw std::invalid_argument("unsupported dtype " + t);
}

}  // namespace grove::pose::tfjs
