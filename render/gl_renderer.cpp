#include "render/gl_renderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "render/atlas.h"
#include "render/gl_program.h"
#include "render/mannequin.h"
#include "render/mannequin_lod.h"
#include "render/primitives.h"
#include "render/shaders_common.h"
#include "render/shaders_sim.h"
#include "render/shaders_studio.h"

namespace grove::render {

const char* to_string(Style s) { return s == Style::Sim ? "sim" : "studio"; }

Style parse_style(const std::string& name) {
  if (name == "sim") return Style::Sim;
  if (name == "studio") return Style::Studio;
  throw std::invalid_argument("unknown style '" + name + "' (valid: sim, studio)");
}

void check_frame_size(int w, int h) {
  for (int v : {w, h}) {
    if (v <= 0) throw std::invalid_argument("frame size " + std::to_string(w) + "x" + std::to_string(h) + ": sizes must be positive");
    if (v > kMaxFrameSize)
      throw std::invalid_argument("frame size " + std::to_string(w) + "x" + std::to_string(h) + ": at most " +
                                  std::to_string(kMaxFrameSize) + " pixels per side");
    if (v % 2)
      throw std::invalid_argument("frame size " + std::to_string(w) + "x" + std::to_string(h) +
                                  ": sizes must be even (video encoders need even sizes)");
  }
}

namespace {

struct Program {
  GLuint id = 0;
  std::unordered_map<std::string, GLint> loc;
};

struct GpuMesh {
  GLuint vao = 0, vbo = 0, vbo2 = 0, ebo = 0;
  GLsizei count = 0;
};

struct Target {
  int w = 0, h = 0, samples = -1;
  GLuint fbo = 0, color = 0, depth = 0;     // draw target (multisampled when samples > 0)
  GLuint resolve_fbo = 0, resolve_color = 0;
};

Mat4f scale4(const Vec3f& s) {
  Mat4f m = Mat4f::Identity();
  m(0, 0) = s.x(), m(1, 1) = s.y(), m(2, 2) = s.z();
  return m;
}
Mat4f translate4(const Vec3f& t) {
  Mat4f m = Mat4f::Identity();
  m.block<3, 1>(0, 3) = t;
  return m;
}
Mat4f ortho(float l, float r, float b, float t, float n, float f) {
  Mat4f m = Mat4f::Identity();
  m(0, 0) = 2 / (r - l), m(1, 1) = 2 / (t - b), m(2, 2) = -2 / (f - n);
  m(0, 3) = -(r + l) / (r - l), m(1, 3) = -(t + b) / (t - b), m(2, 3) = -(f + n) / (f - n);
  return m;
}

}  // namespace

struct GlRenderer::Impl {
  GlContext& ctx;
  RendererOptions opt;
  RenderQuality quality;
  bool timed = false;
  GlApi gl;
  Program mesh_sim, mesh_studio, depth, color, text, bg_sim, bg_studio;
  GpuMesh sphere, capsule, cylinder, box, quad, cone;
  std::map<const void*, GpuMesh> model_meshes;  // per MeshData, uploaded on first use
  std::optional<MannequinMesh> mannequin, mannequin_coarse;
  GpuMesh mannequin_gpu, mannequin_coarse_gpu;
  const GpuMesh* mannequin_drawn = nullptr;  // the one this frame draws
  Target targets[2];
  GLuint shadow_fbo = 0, shadow_tex = 0;
  GLuint line_vao = 0, line_vbo = 0;
  GLuint text_tex = 0;

  Impl(GlContext& c, RendererOptions o) : ctx(c), opt(std::move(o)) {
    quality.msaa_samples = opt.msaa_samples;
    quality.shadow_map_size = opt.shadow_map_size;
    ctx.make_current();
    gl.load([&](const char* n) { return ctx.get_proc(n); });
    const char* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    int major = 0, minor = 0;
    if (!version || std::sscanf(version, "%d.%d", &major, &minor) != 2 || major * 10 + minor < 33)
      throw GlUnavailable(std::string("OpenGL 3.3 core is needed; the context offers ") + (version ? version : "nothing"));
    mesh_sim = program(shaders::kMeshVS, shaders::kSimFS);
    mesh_studio = program(shaders::kMeshVS, shaders::kStudioFS);
    depth = program(shaders::kMeshVS, shaders::kDepthFS);
    color = program(shaders::kColorVS, shaders::kColorFS);
    text = program(shaders::kTextVS, shaders::kTextFS);
    bg_sim = program(shaders::kBackdropVS, shaders::kSimBackdropFS);
    bg_studio = program(shaders::kBackdropVS, shaders::kStudioBackdropFS);
    sphere = upload(unit_sphere());
    capsule = upload(unit_capsule());
    cylinder = upload(unit_cylinder());
    box = upload(unit_box());
    quad = upload(unit_quad());
    cone = upload(unit_cone());
    gl.GenVertexArrays(1, &line_vao);
    gl.GenBuffers(1, &line_vbo);
    gl.BindVertexArray(line_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
    gl.EnableVertexAttribArray(0);
    gl.BindVertexArray(0);
  }

  ~Impl() {
    // Objects die with the context; free them explicitly when it is still ours.
    try {
      ctx.make_current();
    } catch (...) {
      return;
    }
    auto del_mesh = [&](GpuMesh& m) {
      if (m.vao) gl.DeleteVertexArrays(1, &m.vao);
      GLuint b[3] = {m.vbo, m.vbo2, m.ebo};
      gl.DeleteBuffers(3, b);
    };
    for (GpuMesh* m : {&sphere, &capsule, &cylinder, &box, &quad, &cone, &mannequin_gpu, &mannequin_coarse_gpu})
      del_mesh(*m);
    for (auto& kv : model_meshes) del_mesh(kv.second);
    for (auto& t : targets) release(t);
    if (shadow_fbo) gl.DeleteFramebuffers(1, &shadow_fbo);
    if (shadow_tex) gl.DeleteTextures(1, &shadow_tex);
    if (text_tex) gl.DeleteTextures(1, &text_tex);
    gl.DeleteVertexArrays(1, &line_vao);
    gl.DeleteBuffers(1, &line_vbo);
    for (Program* p : {&mesh_sim, &mesh_studio, &depth, &color, &text, &bg_sim, &bg_studio})
      if (p->id) gl.DeleteProgram(p->id);
  }

  // ---- GL object helpers ----
  Program program(const char* vs, const char* fs) {
    Program p;
    p.id = link_program(gl, vs, fs);
    return p;
  }
  GLint U(Program& p, const char* name) {
    auto it = p.loc.find(name);
    if (it != p.loc.end()) return it->second;
    return p.loc[name] = gl.GetUniformLocation(p.id, name);
  }
  void set(Program& p, const char* n, const Mat4f& m) { gl.UniformMatrix4fv(U(p, n), 1, GL_FALSE, m.data()); }
  void set(Program& p, const char* n, const Vec3f& v) { gl.Uniform3fv(U(p, n), 1, v.data()); }
  void set(Program& p, const char* n, const Vec4f& v) { gl.Uniform4fv(U(p, n), 1, v.data()); }
  void set(Program& p, const char* n, float v) { gl.Uniform1f(U(p, n), v); }
  void seti(Program& p, const char* n, int v) { gl.Uniform1i(U(p, n), v); }

  GpuMesh upload(const CpuMesh& m) {
    GpuMesh g;
    gl.GenVertexArrays(1, &g.vao);
    gl.BindVertexArray(g.vao);
    gl.GenBuffers(1, &g.vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.vertices.size() * 4), m.vertices.data(), GL_STATIC_DRAW);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));
    gl.EnableVertexAttribArray(1);
    gl.GenBuffers(1, &g.ebo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * 4), m.indices.data(), GL_STATIC_DRAW);
    g.count = GLsizei(m.indices.size());
    gl.BindVertexArray(0);
    return g;
  }

  GpuMesh upload_mannequin(const MannequinMesh& m) {
    CpuMesh c;
    for (size_t v = 0; v < m.vertex_count(); ++v)
      for (int k = 0; k < 6; ++k) c.vertices.push_back(k < 3 ? m.positions[3 * v + k] : m.normals[3 * v + k - 3]);
    c.indices = m.indices;
    GpuMesh g = upload(c);
    std::vector<float> jw;
    for (size_t v = 0; v < m.vertex_count(); ++v) {
      for (int k = 0; k < 4; ++k) jw.push_back(m.joints[4 * v + k]);
      for (int k = 0; k < 4; ++k) jw.push_back(m.weights[4 * v + k]);
    }
    gl.BindVertexArray(g.vao);
    gl.GenBuffers(1, &g.vbo2);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo2);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(jw.size() * 4), jw.data(), GL_STATIC_DRAW);
    gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 32, nullptr);
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, 32, reinterpret_cast<void*>(16));
    gl.EnableVertexAttribArray(3);
    gl.BindVertexArray(0);
    return g;
  }

  void release(Target& t) {
    if (t.fbo) gl.DeleteFramebuffers(1, &t.fbo);
    if (t.resolve_fbo) gl.DeleteFramebuffers(1, &t.resolve_fbo);
    GLuint rbs[3] = {t.color, t.depth, t.resolve_color};
    gl.DeleteRenderbuffers(3, rbs);
    t = Target{};
  }

  Target& target(int slot, int w, int h, int samples) {
    Target& t = targets[slot];
    if (t.w >= w && t.h >= h && t.samples == samples) return t;
    // Grow only: frames of different sizes and atlases of different shapes share one target.
    if (t.samples == samples) w = std::max(w, t.w), h = std::max(h, t.h);
    release(t);
    t.w = w, t.h = h, t.samples = samples;
    auto storage = [&](GLenum fmt) {
      if (samples > 0) gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, fmt, w, h);
      else gl.RenderbufferStorage(GL_RENDERBUFFER, fmt, w, h);
    };
    gl.GenFramebuffers(1, &t.fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    gl.GenRenderbuffers(1, &t.color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, t.color);
    storage(GL_RGBA8);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
    gl.GenRenderbuffers(1, &t.depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, t.depth);
    storage(GL_DEPTH_COMPONENT24);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlUnavailable("framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " is incomplete");
    gl.GenFramebuffers(1, &t.resolve_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.resolve_fbo);
    gl.GenRenderbuffers(1, &t.resolve_color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, t.resolve_color);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.resolve_color);
    return t;
  }

  int shadow_size = 0;
  // Shadow map resolution follows the frame: about 2.3x its larger side, capped by the option.
  void ensure_shadow_map(int w, int h) {
    const int want = std::min(quality.shadow_map_size, std::max(512, std::max(w, h) * 9 / 4));
    if (shadow_fbo && shadow_size == want) return;
    if (shadow_fbo) gl.DeleteFramebuffers(1, &shadow_fbo), shadow_fbo = 0;
    if (shadow_tex) gl.DeleteTextures(1, &shadow_tex), shadow_tex = 0;
    const int n = shadow_size = want;
    gl.GenTextures(1, &shadow_tex);
    gl.BindTexture(GL_TEXTURE_2D, shadow_tex);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl.GenFramebuffers(1, &shadow_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_tex, 0);
    gl.DrawBuffer(GL_NONE);
    gl.ReadBuffer(GL_NONE);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlUnavailable("shadow framebuffer is incomplete");
  }

  // ---- scene drawing ----
  const MannequinMesh* mannequin_for(const Scene& scene, std::vector<int>* map) {
    // Only models with every humanoid15 body get the mannequin.
    for (const auto& name : humanoid15_bones()) {
      bool found = false;
      for (const auto& b : scene.bones) found = found || b.name == name;
      if (!found) return nullptr;
    }
    if (!mannequin) {
      mannequin = load_mannequin(opt.mannequin_path.empty() ? default_mannequin_path() : opt.mannequin_path);
      mannequin_gpu = upload_mannequin(*mannequin);
    }
    if (quality.coarse_mannequin && !mannequin_coarse) {
      mannequin_coarse = simplified_mannequin(*mannequin, 0.025f);
      mannequin_coarse_gpu = upload_mannequin(*mannequin_coarse);
    }
    const MannequinMesh& mesh = quality.coarse_mannequin ? *mannequin_coarse : *mannequin;
    mannequin_drawn = quality.coarse_mannequin ? &mannequin_coarse_gpu : &mannequin_gpu;
    *map = bind_bones_to_bodies(mesh, scene.bones);
    return map->empty() ? nullptr : &mesh;
  }

  GpuMesh* model_mesh(const Scene& scene, int index) {
    if (!scene.meshes || index < 0 || index >= int(scene.meshes->size())) return nullptr;
    const model::MeshData& md = (*scene.meshes)[size_t(index)];
    auto it = model_meshes.find(&md);
    if (it != model_meshes.end()) return &it->second;
    return &(model_meshes[&md] = upload(mesh_with_normals(md.vertices, md.indices)));
  }

  void draw_mesh(const GpuMesh& m) {
    gl.BindVertexArray(m.vao);
    gl.DrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
  }

  // Draws every item (and the mannequin) with program p; colours set unless depth-only.
  void draw_items(Program& p, const Scene& scene, const MannequinMesh* man, const std::vector<int>& map,
                  bool colors) {
    seti(p, "uSkinned", 0);
    for (const auto& it : scene.items) {
      if (man && it.body >= 0) continue;  // the mannequin replaces the body geoms
      if (colors) set(p, "uColor", it.rgba);
      gl.Uniform2f(U(p, "uCapsule"), 0, 0);
      const GpuMesh* mesh = nullptr;
      Mat4f model = it.transform;
      switch (it.type) {
        case model::GeomType::Sphere: mesh = &sphere; model = model * scale4(Vec3f::Constant(it.size[0])); break;
        case model::GeomType::Capsule:
          mesh = &capsule;
          gl.Uniform2f(U(p, "uCapsule"), std::max(it.size[0], 1e-4f), it.size[1]);
          break;
        case model::GeomType::Cylinder: mesh = &cylinder; model = model * scale4(Vec3f(it.size[0], it.size[0], it.size[1])); break;
        case model::GeomType::Box: mesh = &box; model = model * scale4(it.size); break;
        case model::GeomType::Mesh: mesh = model_mesh(scene, it.mesh); break;
        case model::GeomType::Plane: break;
      }
      if (!mesh) continue;
      set(p, "uModel", model);
      draw_mesh(*mesh);
    }
    gl.Uniform2f(U(p, "uCapsule"), 0, 0);
    if (man) {
      std::vector<Mat4f> bones(man->bone_names.size());
      for (size_t b = 0; b < bones.size(); ++b) bones[b] = scene.bones[size_t(map[b])].world * man->inverse_bind[b];
      gl.UniformMatrix4fv(U(p, "uBones"), GLsizei(bones.size()), GL_FALSE, bones[0].data());
      seti(p, "uSkinned", 1);
      set(p, "uModel", Mat4f(Mat4f::Identity()));
      if (colors) set(p, "uColor", Vec4f(0.74f, 0.70f, 0.66f, 1.0f));
      draw_mesh(*mannequin_drawn);
      seti(p, "uSkinned", 0);
    }
  }

  void draw_backdrop(Program& p, int x0, int y0, int w, int h) {
    gl.UseProgram(p.id);
    gl.Uniform2f(U(p, "uOrigin"), float(x0), float(y0));
    gl.Uniform2f(U(p, "uViewport"), float(w), float(h));
    gl.DepthMask(GL_FALSE);
    gl.Disable(GL_DEPTH_TEST);
    draw_mesh(quad);
    gl.DepthMask(GL_TRUE);
    gl.Enable(GL_DEPTH_TEST);
  }

  void draw_overlays(const Scene& scene, const Mat4f& view_proj, int w, int h) {
    const Overlays& ov = scene.overlays;
    if (ov.empty()) return;
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(color.id);
    set(color, "uViewProj", view_proj);
    if (!ov.polygons.empty()) {
      // Convex: a triangle fan written out as triangles, blended over the floor.
      gl.Enable(GL_BLEND);
      gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      set(color, "uModel", Mat4f(Mat4f::Identity()));
      for (const auto& poly : ov.polygons) {
        std::vector<float> v;
        for (size_t i = 1; i + 1 < poly.points.size(); ++i)
          for (const Vec3f* q : {&poly.points[0], &poly.points[i], &poly.points[i + 1]})
            v.insert(v.end(), {q->x(), q->y(), q->z()});
        if (v.empty()) continue;
        gl.BindVertexArray(line_vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
        set(color, "uColor", poly.rgba);
        gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(v.size() / 3));
      }
      gl.Disable(GL_BLEND);
    }
    if (!ov.lines.empty()) {
      set(color, "uModel", Mat4f(Mat4f::Identity()));
      for (const auto& l : ov.lines) {
        float v[6] = {l.a.x(), l.a.y(), l.a.z(), l.b.x(), l.b.y(), l.b.z()};
        gl.BindVertexArray(line_vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
        gl.BufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STREAM_DRAW);
        set(color, "uColor", l.rgba);
        gl.DrawArrays(GL_LINES, 0, 2);
      }
    }
    for (const auto& a : ov.arrows) draw_arrow(a);
    for (const auto& m : ov.markers) {
      set(color, "uModel", Mat4f(translate4(m.pos) * scale4(Vec3f::Constant(m.radius))));
      set(color, "uColor", m.rgba);
      draw_mesh(sphere);
    }
    if (!ov.labels.empty()) draw_labels(ov.labels, view_proj, w, h);
    gl.Enable(GL_DEPTH_TEST);
  }

  // A cylinder shaft from a.from and a cone tip ending at a.to (colour program bound).
  void draw_arrow(const Arrow& a) {
    const Vec3f d = a.to - a.from;
    const float len = d.norm();
    if (len < 1e-5f || a.radius <= 0) return;
    const Vec3f z = d / len;
    Mat4f rot = Mat4f::Identity();
    rot.block<3, 3>(0, 0) = Eigen::Quaternionf::FromTwoVectors(Vec3f::UnitZ(), z).toRotationMatrix();
    const float tip = a.tip ? std::min(0.4f * len, 5.0f * a.radius) : 0.0f;
    const float shaft = len - tip;
    set(color, "uColor", a.rgba);
    if (shaft > 0) {
      set(color, "uModel", Mat4f(translate4(a.from + z * (0.5f * shaft)) * rot * scale4(Vec3f(a.radius, a.radius, 0.5f * shaft))));
      draw_mesh(cylinder);
    }
    if (tip > 0) {
      set(color, "uModel", Mat4f(translate4(a.from + z * shaft) * rot * scale4(Vec3f(2.5f * a.radius, 2.5f * a.radius, tip))));
      draw_mesh(cone);
    }
  }

  // Text is rasterised with OpenCV's Hershey font into a one-channel texture per label.
  void draw_labels(const std::vector<Label>& labels, const Mat4f& view_proj, int w, int h) {
    if (!text_tex) gl.GenTextures(1, &text_tex);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.UseProgram(text.id);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, text_tex);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    seti(text, "uTex", 0);
    const double scale = std::max(0.35, h / 600.0);
    for (const auto& l : labels) {
      int base = 0;
      cv::Size sz = cv::getTextSize(l.text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
      cv::Mat img(sz.height + base + 4, sz.width + 4, CV_8UC1, cv::Scalar(0));
      cv::putText(img, l.text, {2, sz.height + 2}, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255), 1, cv::LINE_AA);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, img.cols, img.rows, 0, GL_RED, GL_UNSIGNED_BYTE, img.data);
      float px = l.x, py = l.y;
      if (!l.screen) {
        Eigen::Vector4f c = view_proj * Eigen::Vector4f(l.world.x(), l.world.y(), l.world.z(), 1.0f);
        if (c.w() <= 0) continue;
        px = (c.x() / c.w() * 0.5f + 0.5f) * float(w);
        py = (0.5f - c.y() / c.w() * 0.5f) * float(h);
      }
      // Rect in NDC: bottom-left corner and size.
      float nx = px / float(w) * 2 - 1, ny = 1 - (py + float(img.rows)) / float(h) * 2;
      gl.Uniform4fv(U(text, "uRect"), 1, Vec4f(nx, ny, 2.0f * img.cols / float(w), 2.0f * img.rows / float(h)).data());
      set(text, "uColor", l.rgba);
      draw_mesh(quad);
    }
    gl.Disable(GL_BLEND);
  }

  int samples_for(Style style) const { return style == Style::Studio ? quality.msaa_samples : 0; }

  // Timing of the parts of a frame (set_timed): the GL work so far is finished first.
  using Clock = std::chrono::steady_clock;
  Clock::time_point mark;
  double lap() {
    gl.Finish();
    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - mark).count();
    mark = now;
    return ms;
  }
  // Slot 1 holds the multisampled target, slot 0 the plain one: switching the quality between
  // frames (the studio viewport) keeps both instead of reallocating.
  Target& target_for(Style style, int w, int h) {
    const int samples = samples_for(style);
    return target(samples > 0 ? 1 : 0, w, h, samples);
  }

  // Draws the whole frame into the target of its style; returns it.
  Target& draw(const Scene& scene, const CameraPose& cam, Style style, int w, int h, RenderStats* stats) {
    check_frame_size(w, h);
    ctx.make_current();
    Target& t = target_for(style, w, h);
    draw_view(scene, cam, style, t, 0, 0, w, h, stats);
    return t;
  }

  // Draws one view into the w x h tile at (x0, y0) of t (GL coordinates, origin bottom-left).
  // A tile renders the same pixels as a frame of its own: viewport and scissor move it, and
  // every screen-space term is taken relative to the tile's origin.
  void draw_view(const Scene& scene, const CameraPose& cam, Style style, Target& t, int x0, int y0, int w, int h,
                 RenderStats* stats) {
    std::vector<int> map;
    const MannequinMesh* man = style == Style::Studio ? mannequin_for(scene, &map) : nullptr;
    if (stats) stats->used_mannequin = man != nullptr;
    const float aspect = float(w) / float(h);
    const Vec3f center = scene.center();
    const float radius = std::max(scene.radius(), 0.3f);
    const float dist = (cam.eye - center).norm();
    const Mat4f view_proj =
        cam.projection(aspect, std::max(0.02f, (dist - radius) * 0.05f), dist + radius + 60.0f) * cam.view();
    gl.Disable(GL_CULL_FACE);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    const Vec3f fl_center(center.x(), center.y(), scene.floor_z);
    const float floor_half = 60.0f;
    const Mat4f floor_model = translate4(fl_center - Vec3f(floor_half, floor_half, 0)) *
                              scale4(Vec3f(2 * floor_half, 2 * floor_half, 1));
    const float floor_fade = std::max(3.0f * radius, 2.5f);
    const Mat4f studio_floor_model = translate4(fl_center - Vec3f(floor_fade, floor_fade, 0)) *
                                     scale4(Vec3f(2 * floor_fade, 2 * floor_fade, 1));

    Mat4f light_vp = Mat4f::Identity();
    Vec3f key, fill, rim;
    const bool shadows = style == Style::Studio && quality.shadow_map_size > 0;
    if (timed) mark = Clock::now();
    if (style == Style::Studio) {
      // Lights are placed relative to the camera so every viewpoint is lit the same way.
      Vec3f f = cam.target - cam.eye;
      f.z() = 0;
      if (f.norm() < 1e-4f) f = Vec3f(-1, 0, 0);
      f.normalize();
      Vec3f r = f.cross(Vec3f(0, 0, 1)).normalized();
      key = (-0.8f * f - 0.75f * r + 1.1f * Vec3f::UnitZ()).normalized();
      fill = (-0.8f * f + 0.9f * r + 0.35f * Vec3f::UnitZ()).normalized();
      rim = (1.0f * f + 0.35f * r + 0.7f * Vec3f::UnitZ()).normalized();
    }
    if (shadows) {
      ensure_shadow_map(w, h);
      const float R = radius + 0.6f;
      CameraPose lc;
      lc.eye = center + key * (3 * R);
      lc.target = center;
      lc.up = std::abs(key.z()) > 0.99f ? Vec3f(1, 0, 0) : Vec3f(0, 0, 1);
      light_vp = ortho(-R, R, -R, R, 0.5f * R, 6 * R) * lc.view();
      gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
      gl.Viewport(0, 0, shadow_size, shadow_size);
      gl.Clear(GL_DEPTH_BUFFER_BIT);
      gl.UseProgram(depth.id);
      set(depth, "uViewProj", light_vp);
      set(depth, "uLightViewProj", light_vp);
      gl.Enable(GL_POLYGON_OFFSET_FILL);
      gl.PolygonOffset(1.5f, 2.0f);
      draw_items(depth, scene, man, map, false);
      gl.Disable(GL_POLYGON_OFFSET_FILL);
      if (timed && stats) stats->timings.shadow_ms = lap();
    }

    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    gl.Viewport(x0, y0, w, h);
    gl.Scissor(x0, y0, w, h);
    gl.Enable(GL_SCISSOR_TEST);
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    Program& p = style == Style::Studio ? mesh_studio : mesh_sim;
    draw_backdrop(style == Style::Studio ? bg_studio : bg_sim, x0, y0, w, h);
    gl.UseProgram(p.id);
    set(p, "uViewProj", view_proj);
    set(p, "uLightViewProj", light_vp);
    set(p, "uEye", cam.eye);
    if (style == Style::Studio) {
      set(p, "uKeyDir", key);
      set(p, "uFillDir", fill);
      set(p, "uRimDir", rim);
      set(p, "uCenter", center);
      gl.Uniform2f(U(p, "uOrigin"), float(x0), float(y0));
      gl.Uniform2f(U(p, "uViewport"), float(w), float(h));
      set(p, "uFloorFade", floor_fade);
      seti(p, "uShadowOn", shadows ? 1 : 0);
      seti(p, "uShadowTaps", quality.soft_shadows ? 3 : 1);
      set(p, "uShadowTexel", shadows ? 1.0f / float(shadow_size) : 0.0f);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, shadows ? shadow_tex : 0);
      seti(p, "uShadow", 0);
    }
    if (scene.has_floor) {
      seti(p, "uFloor", 1);
      seti(p, "uSkinned", 0);
      gl.Uniform2f(U(p, "uCapsule"), 0, 0);
      // The studio floor fades into the backdrop at floor_fade from the centre; beyond it the
      // backdrop shows the same colour, so the quad ends there (fewer shaded pixels).
      set(p, "uModel", style == Style::Studio ? studio_floor_model : floor_model);
      set(p, "uColor", Vec4f(0.5f, 0.5f, 0.5f, 1.0f));
      draw_mesh(quad);
    }
    seti(p, "uFloor", 0);
    draw_items(p, scene, man, map, true);
    draw_overlays(scene, view_proj, w, h);
    gl.Disable(GL_SCISSOR_TEST);
    gl.BindVertexArray(0);
    if (timed && stats) stats->timings.draw_ms = lap();
  }

  // Reads the w x h tiles of a drawn atlas back as images, resolving MSAA.
  void read_tiles(Target& t, int cols, int count, int w, int h, std::vector<reward::Image>& out,
                  RenderTimings* timings = nullptr) {
    const int rows = (count + cols - 1) / cols;
    const int aw = (count < cols ? count : cols) * w, ah = rows * h;
    GLuint read_fbo = t.fbo;
    if (t.samples > 0) {
      gl.BindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
      gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, t.resolve_fbo);
      gl.BlitFramebuffer(0, 0, aw, ah, 0, 0, aw, ah, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      read_fbo = t.resolve_fbo;
      if (timings) timings->resolve_ms = lap();
    }
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    rgba.resize(size_t(aw) * ah * 4);
    gl.ReadPixels(0, 0, aw, ah, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    split_atlas(rgba, aw, cols, count, w, h, out);
    if (timings) timings->readback_ms = lap();
  }
  std::vector<uint8_t> rgba;  // read-back scratch
};

GlRenderer::GlRenderer(GlContext& context, RendererOptions options)
    : impl_(std::make_unique<Impl>(context, std::move(options))) {}
GlRenderer::~GlRenderer() = default;

RenderStats GlRenderer::render_to_bound_framebuffer(const Scene& scene, const CameraPose& camera, Style style,
                                                    int width, int height) {
  auto& gl = impl_->gl;
  GLint bound = 0;
  gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
  RenderStats stats;
  Target& t = impl_->draw(scene, camera, style, width, height, &stats);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(bound));
  gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, GLuint(bound));
  return stats;
}

reward::Image GlRenderer::render_image(const Scene& scene, const CameraPose& camera, Style style, int width,
                                       int height, RenderStats* stats) {
  return std::move(render_images({{&scene, camera}}, style, width, height, stats).front());
}

std::vector<reward::Image> GlRenderer::render_images(const std::vector<View>& views, Style style, int width,
                                                     int height, RenderStats* stats) {
  check_frame_size(width, height);
  auto& I = *impl_;
  I.ctx.make_current();
  std::vector<reward::Image> out;
  if (views.empty()) return out;
  out.reserve(views.size());
  // Small frames are drawn as tiles of an atlas (render/atlas.h); multisampled atlases are
  // kept smaller (4 samples per pixel).
  GLint max_rb = 0;
  I.gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  const int side = std::min(I.samples_for(style) > 0 ? kAtlasSideMultisampled : kAtlasSide, std::max(int(max_rb), 2));
  const int n = int(views.size());
  const AtlasLayout layout = atlas_layout(n, width, height, side);
  const int cols = layout.cols;
  const auto t0 = Impl::Clock::now();
  Target& t = I.target_for(style, cols * width, layout.rows * height);
  RenderStats first;
  for (int start = 0; start < n; start += layout.per_atlas()) {
    const int count = std::min(layout.per_atlas(), n - start);
    for (int k = 0; k < count; ++k) {
      const View& v = views[size_t(start + k)];
      RenderStats s;
      I.draw_view(*v.scene, v.camera, style, t, (k % cols) * width, (k / cols) * height, width, height, &s);
      if (start + k == 0) first = s;
    }
    if (I.timed) I.mark = Impl::Clock::now();
    I.read_tiles(t, cols, count, width, height, out, I.timed && start == 0 ? &first.timings : nullptr);
  }
  if (I.timed) first.timings.total_ms = std::chrono::duration<double, std::milli>(Impl::Clock::now() - t0).count();
  if (stats) *stats = first;
  return out;
}

void GlRenderer::set_quality(const RenderQuality& q) {
  if (q.msaa_samples < 0 || q.shadow_map_size < 0)
    throw std::invalid_argument("render quality: msaa_samples and shadow_map_size must be >= 0");
  impl_->quality = q;
}
RenderQuality GlRenderer::quality() const { return impl_->quality; }
void GlRenderer::set_timed(bool timed) { impl_->timed = timed; }

std::string GlRenderer::gl_version() const {
  const GLubyte* s = impl_->gl.GetString(GL_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "";
}
std::string GlRenderer::gl_renderer_name() const {
  const GLubyte* s = impl_->gl.GetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace grove::render
