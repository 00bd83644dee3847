// TfjsGraph on tiny graphs written by the test: TF SAME padding (asymmetric), HWIO and
// depthwise filter layouts, fp16 dequantisation, `name:index` refs, resize semantics and the
// load errors. Expected values come from naive loops written here with TensorFlow's formulas.
#include <cmath>
#include <cstring>
#include <random>

#include <nlohmann/json.hpp>

#include "engine/pose/tfjs_graph.h"
#include "tests/engine/pose/pose_test_util.h"

namespace grove::pose {
namespace {

namespace fs = std::filesystem;

using nlohmann::json;

std::string b64(const std::string& s) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  uint32_t val = 0;  // unsigned: the shifts below push old bits out (an int overflowed: UB)
  int bits = -6;
  for (unsigned char c : s) {
    val = (val << 8) + c, bits += 8;
    while (bits >= 0) out.push_back(t[(val >> bits) & 0x3F]), bits -= 6;
  }
  if (bits > -6) out.push_back(t[((val << 8) >> (bits + 8)) & 0x3F]);
  while (out.size() % 4) out.push_back('=');
  return out;
}

uint16_t to_half(float f) {  // normal numbers only (the test's values are)
  if (f == 0.0f) return 0;
  uint32_t x;
  std::memcpy(&x, &f, 4);
  const uint32_t sign = (x >> 16) & 0x8000;
  const int exp = int((x >> 23) & 0xFF) - 127 + 15;
  const uint32_t mant = (x >> 13) & 0x3FF;  // lint: not a body state
  return uint16_t(sign | (uint32_t(exp) << 10) | mant);
}

// A graph under construction: nodes plus float weights (stored as fp32 or fp16).
struct GraphBuilder {
  json nodes = json::array();
  json weights = json::array();
  std::string bin;
  void placeholder(const std::string& name, std::vector<int64_t> shape, const std::string& dtype = "DT_FLOAT") {
    json dims = json::array();
    for (int64_t d : shape) dims.push_back({{"size", std::to_string(d)}});
    nodes.push_back({{"name", name}, {"op", "Placeholder"}, {"attr", {{"dtype", {{"type", dtype}}}, {"shape", {{"shape", {{"dim", dims}}}}}}}});
  }
  void constant(const std::string& name, std::vector<int64_t> shape, const std::vector<float>& v, bool fp16 = false) {
    nodes.push_back({{"name", name}, {"op", "Const"}, {"attr", json::object()}});
    json w = {{"name", name}, {"shape", shape}, {"dtype", "float32"}};
    if (fp16) {
      w["quantization"] = {{"dtype", "float16"}, {"original_dtype", "float32"}};
      for (float f : v) {
        uint16_t h = to_half(f);
        bin.append(reinterpret_cast<const char*>(&h), 2);
      }
    } else {
      bin.append(reinterpret_cast<const char*>(v.data()), v.size() * 4);
    }
    weights.push_back(w);
  }
  void int_constant(const std::string& name, std::vector<int64_t> shape, const std::vector<int32_t>& v) {
    nodes.push_back({{"name", name}, {"op", "Const"}, {"attr", json::object()}});
    weights.push_back({{"name", name}, {"shape", shape}, {"dtype", "int32"}});
    bin.append(reinterpret_cast<const char*>(v.data()), v.size() * 4);
  }
  void node(const std::string& name, const std::string& op, std::vector<std::string> inputs, json attr = json::object()) {
    nodes.push_back({{"name", name}, {"op", op}, {"input", inputs}, {"attr", attr}});
  }
  std::string write(const fs::path& dir, const std::string& bin_name = "w.bin", size_t truncate = 0) {
    json m = {{"format", "graph-model"},
              {"modelTopology", {{"node", nodes}}},
              {"weightsManifest", json::array({{{"paths", {bin_name}}, {"weights", weights}}})}};
    posetest::write_file(dir / "model.json", m.dump());
    posetest::write_file(dir / bin_name, bin.substr(0, bin.size() - truncate));
    return (dir / "model.json").string();
  }
};

json strides(int s) { return {{"list", {{"i", {"1", std::to_string(s), std::to_string(s), "1"}}}}}; }
json str(const std::string& s) { return {{"s", b64(s)}}; }

std::vector<float> seq(size_t n, float scale, int seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> v(n);
  for (float& x : v) x = u(rng) * scale;
  return v;
}

NdArray arr(std::vector<int64_t> shape, std::vector<float> v) {
  NdArray a;
  a.shape = shape;
  a.f = v;
  return a;
}

TEST(TfjsGraph, FusedConvSameStride2PadsAfterAndUsesHwio) {
  const int H = 6, W = 7, C = 2, O = 3, K = 3, S = 2;
  GraphBuilder b;
  b.placeholder("x", {1, H, W, C});
  std::vector<float> f = seq(K * K * C * O, 1, 1), bias = {0.5f, -0.25f, 1.0f};
  b.constant("f", {K, K, C, O}, f);
  b.constant("b", {O}, bias);
  b.node("y", "_FusedConv2D", {"x", "f", "b"},
         {{"strides", strides(S)}, {"padding", str("SAME")}, {"data_format", str("NHWC")},
          {"fused_ops", {{"list", {{"s", {b64("BiasAdd"), b64("Relu")}}}}}}});
  fs::path d = posetest::temp_dir("conv");
  TfjsGraph g = TfjsGraph::load(b.write(d));
  std::vector<float> x = seq(H * W * C, 2, 2);
  NdArray y = g.run({{"x", arr({1, H, W, C}, x)}}, {"y"}).at("y");
  // TensorFlow SAME: out = ceil(in / s); the odd padding row/column goes after.
  const int OH = (H + S - 1) / S, OW = (W + S - 1) / S;
  const int pt = std::max((OH - 1) * S + K - H, 0) / 2, pl = std::max((OW - 1) * S + K - W, 0) / 2;
  ASSERT_EQ(y.shape, (std::vector<int64_t>{1, OH, OW, O}));
  EXPECT_EQ(pt, 0);  // H: total padding 1 -> 0 before, 1 after
  for (int oy = 0; oy < OH; ++oy)
    for (int ox = 0; ox < OW; ++ox)
      for (int o = 0; o < O; ++o) {
        double acc = bias[o];
        for (int ky = 0; ky < K; ++ky)
          for (int kx = 0; kx < K; ++kx)
            for (int c = 0; c < C; ++c) {
              const int iy = oy * S + ky - pt, ix = ox * S + kx - pl;
              if (iy < 0 || iy >= H || ix < 0 || ix >= W) continue;
              acc += x[(iy * W + ix) * C + c] * f[((ky * K + kx) * C + c) * O + o];
            }
        EXPECT_NEAR(y.f[(oy * OW + ox) * O + o], std::max(acc, 0.0), 1e-5) << oy << "," << ox << "," << o;
      }
}

TEST(TfjsGraph, DepthwiseMultiplierLayoutAndFp16Weights) {
  const int H = 5, W = 4, C = 2, M = 2, K = 3;
  GraphBuilder b;
  b.placeholder("x", {1, H, W, C});
  // fp16-exact values: multiples of 1/8 in [-2, 2].
  std::vector<float> f(K * K * C * M);
  for (size_t k = 0; k < f.size(); ++k) f[k] = float(int(k * 7 % 33) - 16) / 8.0f;
  b.constant("f", {K, K, C, M}, f, /*fp16=*/true);
  b.node("y", "DepthwiseConv2dNative", {"x", "f"},
         {{"strides", strides(1)}, {"padding", str("SAME")}, {"data_format", str("NHWC")}});
  fs::path d = posetest::temp_dir("dw");
  TfjsGraph g = TfjsGraph::load(b.write(d));
  std::vector<float> x = seq(H * W * C, 1, 3);
  NdArray y = g.run({{"x", arr({1, H, W, C}, x)}}, {"y"}).at("y");
  ASSERT_EQ(y.shape, (std::vector<int64_t>{1, H, W, C * M}));
  for (int oy = 0; oy < H; ++oy)
    for (int ox = 0; ox < W; ++ox)
      for (int c = 0; c < C; ++c)
        for (int m = 0; m < M; ++m) {
          double acc = 0;
          for (int ky = 0; ky < K; ++ky)
            for (int kx = 0; kx < K; ++kx) {
              const int iy = oy + ky - 1, ix = ox + kx - 1;
              if (iy < 0 || iy >= H || ix < 0 || ix >= W) continue;
              acc += x[(iy * W + ix) * C + c] * f[((ky * K + kx) * C + c) * M + m];
            }
          // Output channel c * M + m, as TensorFlow orders a depthwise multiplier.
          EXPECT_NEAR(y.f[(oy * W + ox) * C * M + c * M + m], acc, 1e-5);
        }
}

TEST(TfjsGraph, OutputIndexRefsPickTheRightOutput) {
  GraphBuilder b;
  b.placeholder("x", {3, 2});
  b.node("parts", "Unpack", {"x"}, {{"axis", {{"i", "0"}}}, {"num", {{"i", "3"}}}});
  b.node("sum", "AddV2", {"parts:2", "parts:0"});
  fs::path d = posetest::temp_dir("refs");
  TfjsGraph g = TfjsGraph::load(b.write(d));
  NdArray y = g.run({{"x", arr({3, 2}, {1, 2, 10, 20, 100, 200})}}, {"sum", "parts:1"}).at("sum");
  EXPECT_EQ(y.f, (std::vector<float>{101, 202}));
  EXPECT_EQ(g.run({{"x", arr({3, 2}, {1, 2, 10, 20, 100, 200})}}, {"parts:1"}).at("parts:1").f,
            (std::vector<float>{10, 20}));
}

// Three axes: a strided range, a shrunk axis and a masked (full) one. The index list grows past
// its first allocation here, which is where the sanitizer build caught LibTorch's TensorIndex
// move reading an uninitialised bool before strided_slice_op reserved the list.
TEST(TfjsGraph, StridedSliceRangesShrinksAndMasks) {
  GraphBuilder b;
  b.placeholder("x", {4, 3, 2});
  b.int_constant("begin", {3}, {1, 2, 0});
  b.int_constant("end", {3}, {4, 3, 1});
  b.int_constant("strides", {3}, {2, 1, 1});
  // Axis 1 is shrunk (index 2), axis 2 keeps its full range (end_mask bit 2).
  b.node("y", "StridedSlice", {"x", "begin", "end", "strides"},
         {{"begin_mask", {{"i", "0"}}}, {"end_mask", {{"i", "4"}}}, {"ellipsis_mask", {{"i", "0"}}},
          {"new_axis_mask", {{"i", "0"}}}, {"shrink_axis_mask", {{"i", "2"}}}});
  fs::path d = posetest::temp_dir("strided_slice");
  TfjsGraph g = TfjsGraph::load(b.write(d));
  std::vector<float> x(24);
  for (size_t i = 0; i < x.size(); ++i) x[i] = float(i);  // x[a][b][c] = 6a + 2b + c
  NdArray y = g.run({{"x", arr({4, 3, 2}, x)}}, {"y"}).at("y");
  ASSERT_EQ(y.shape, (std::vector<int64_t>{2, 2}));
  EXPECT_EQ(y.f, (std::vector<float>{10, 11, 22, 23}));  // a in {1, 3}, b = 2, c in {0, 1}
}

TEST(TfjsGraph, ResizeBilinearHalfPixelMatchesTensorFlowFormula) {
  GraphBuilder b;
  b.placeholder("x", {1, 3, 4, 1});
  b.int_constant("size", {2}, {5, 7});
  b.node("y", "ResizeBilinear", {"x", "size"}, {{"half_pixel_centers", {{"b", true}}}, {"align_corners", {{"b", false}}}});
  fs::path d = posetest::temp_dir("resize");
  TfjsGraph g = TfjsGraph::load(b.write(d));
  std::vector<float> x = seq(12, 5, 4);
  NdArray y = g.run({{"x", arr({1, 3, 4, 1}, x)}}, {"y"}).at("y");
  ASSERT_EQ(y.shape, (std::vector<int64_t>{1, 5, 7, 1}));
  for (int oy = 0; oy < 5; ++oy)
    for (int ox = 0; ox < 7; ++ox) {
      const double sy = (oy + 0.5) * 3 / 5.0 - 0.5, sx = (ox + 0.5) * 4 / 7.0 - 0.5;
      const int y0 = std::max(0, int(std::floor(sy))), y1 = std::min(2, int(std::ceil(sy)));
      const int x0 = std::max(0, int(std::floor(sx))), x1 = std::min(3, int(std::ceil(sx)));
      const double fy = sy - std::floor(sy), fx = sx - std::floor(sx);
      auto at = [&](int yy, int xx) { return x[yy * 4 + xx]; };
      const double top = at(y0, x0) + (at(y0, x1) - at(y0, x0)) * fx;
      const double bot = at(y1, x0) + (at(y1, x1) - at(y1, x0)) * fx;
      EXPECT_NEAR(y.f[oy * 7 + ox], top + (bot - top) * fy, 1e-5);
    }
}

TEST(TfjsGraph, MaxPoolSamePadsWithMinusInfinity) {
  GraphBuilder b;
  b.placeholder("x", {1, 3, 3, 1});
  b.node("y", "MaxPool", {"x"},
         {{"ksize", {{"list", {{"i", {"1", "2", "2", "1"}}}}}}, {"strides", strides(2)}, {"padding", str("SAME")}});
  fs::path d = posetest::temp_dir("pool");
  TfjsGraph g = TfjsGraph::load(b.write(d));
  NdArray y = g.run({{"x", arr({1, 3, 3, 1}, {-9, -8, -7, -6, -5, -4, -3, -2, -1})}}, {"y"}).at("y");
  // Windows: {-9,-8,-6,-5}, {-7,-4}, {-3,-2}, {-1}: padding never wins even when all are negative.
  EXPECT_EQ(y.f, (std::vector<float>{-5, -4, -2, -1}));
}

TEST(TfjsGraph, LoadErrorsNameTheProblem) {
  fs::path d = posetest::temp_dir("errors");
  {
    GraphBuilder b;
    b.placeholder("x", {1});
    b.node("y", "NonMaxSuppressionV5", {"x"});
    b.node("z", "FancyOp", {"x"});
    try {
      TfjsGraph::load(b.write(d));
      FAIL() << "unsupported ops loaded";
    } catch (const TfjsError& e) {
      EXPECT_NE(std::string(e.what()).find("NonMaxSuppressionV5, FancyOp"), std::string::npos) << e.what();
    }
  }
  {
    GraphBuilder b;
    b.constant("c", {4}, {1, 2, 3, 4});
    try {
      TfjsGraph::load(b.write(d, "w.bin", 3));
      FAIL() << "short weights loaded";
    } catch (const TfjsError& e) {
      EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos) << e.what();
    }
  }
  {
    GraphBuilder b;
    b.placeholder("x", {1});
    b.node("y", "Relu", {"nothere:0"});
    EXPECT_THROW(TfjsGraph::load(b.write(d)), TfjsError);
  }
  EXPECT_THROW(TfjsGraph::load((d / "missing.json").string()), TfjsError);
  posetest::write_file(d / "bad.json", "{not json");
  EXPECT_THROW(TfjsGraph::load((d / "bad.json").string()), TfjsError);
}

TEST(TfjsGraph, WrongInputShapeIsAnError) {
  GraphBuilder b;
  b.placeholder("x", {1, 4});
  b.node("y", "Relu", {"x"});
  fs::path d = posetest::temp_dir("shape");
  json m;
  TfjsGraph g = TfjsGraph::load(b.write(d));
  // No signature: the placeholder's own shape is not enforced, but a bad value count is.
  NdArray bad = arr({1, 4}, {1, 2, 3});
  EXPECT_THROW(g.run({{"x", bad}}, {"y"}), TfjsError);
  EXPECT_THROW(g.run({}, {"y"}), TfjsError);  // placeholder not fed
}

}  // namespace
}  // namespace grove::pose
