#include "render/plot_renderer.hpp"

#include <algorithm>
#include <cmath>

#include "render/font_atlas.hpp"
#include "render/gl_context.hpp"
#include "render/offscreen_target.hpp"
#include "render/shader_program.hpp"

namespace sievelab {
namespace {

// A thin horizontal or vertical line at coordinate c, width w: its centre on a pixel centre
// (odd widths) or edge (even), so that it stays crisp.
float snap(float c, float w) {
  const bool odd = static_cast<int>(std::lround(w)) % 2 == 1;
  return odd ? std::floor(c) + 0.5f : std::round(c);
}

}  // namespace

struct PlotRenderer::Impl {
  ShaderProgram program;
  FontAtlas atlas;
  GLuint texture = 0, vao = 0, vbo = 0;
  OffscreenTarget target;
  std::vector<float> vertices;  // (n x 8): x, y, u, v, r, g, b, a

  void vertex(float x, float y, float u, float v, const PlotColour& c) {
    vertices.insert(vertices.end(), {x, y, u, v, c.r, c.g, c.b, c.a});
  }
  void quad(const std::array<float, 2> (&p)[4], const PlotColour& c, float u0, float v0, float u1, float v1) {
    vertex(p[0][0], p[0][1], u0, v0, c), vertex(p[1][0], p[1][1], u1, v0, c), vertex(p[2][0], p[2][1], u1, v1, c);
    vertex(p[0][0], p[0][1], u0, v0, c), vertex(p[2][0], p[2][1], u1, v1, c), vertex(p[3][0], p[3][1], u0, v1, c);
  }
  void solid_quad(const std::array<float, 2> (&p)[4], const PlotColour& c) {
    const auto [u, v] = atlas.white_uv();
    quad(p, c, u, v, u, v);
  }
  void rect(float x0, float y0, float x1, float y1, const PlotColour& c) {
    solid_quad({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, c);
  }
  // A segment as a quad with square caps (half the width past each end), which also fills
  // the joints of a polyline.
  void segment(std::array<float, 2> a, std::array<float, 2> b, float w, const PlotColour& c) {
    if (a[0] == b[0]) a[0] = b[0] = snap(a[0], w);
    if (a[1] == b[1]) a[1] = b[1] = snap(a[1], w);
    float dx = b[0] - a[0], dy = b[1] - a[1];
    const float length = std::hypot(dx, dy);
    if (length == 0) return;
    dx *= 0.5f * w / length, dy *= 0.5f * w / length;  // half-width along and across
    solid_quad({{a[0] - dx + dy, a[1] - dy - dx}, {b[0] + dx + dy, b[1] + dy - dx},
                {b[0] + dx - dy, b[1] + dy + dx}, {a[0] - dx - dy, a[1] - dy + dx}}, c);
  }
  void text(const PlotText& t) {
    const float w = atlas.text_width(t.text, t.size_px);
    float x = t.x_px - (t.align == TextAlign::centre ? 0.5f * w : t.align == TextAlign::right ? w : 0);
    float y = t.y_px - (t.baseline == TextBaseline::middle ? 0.5f * t.size_px : t.baseline == TextBaseline::bottom ? t.size_px : 0);
    x = std::round(x), y = std::round(y);
    atlas.layout(t.text, t.size_px, x, y, [&](const GlyphQuad& q) {
      quad({{q.x0, q.y0}, {q.x1, q.y0}, {q.x1, q.y1}, {q.x0, q.y1}}, t.colour, q.u0, q.v0, q.u1, q.v1);
    });
  }
  void upload_atlas() {
    if (!texture) gl::GenTextures(1, &texture);
    gl::BindTexture(GL_TEXTURE_2D, texture);
    gl::PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl::TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width(), atlas.height(), 0, GL_RED, GL_UNSIGNED_BYTE, atlas.coverage().data());
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  // Bakes the atlas again when the primitives ask for a size it lacks.
  void ensure_sizes(const std::vector<float>& wanted) {
    std::vector<float> sizes = atlas.sizes();
    bool missing = false;
    for (float s : wanted) {
      if (!atlas.has_size(s) && std::find(sizes.begin(), sizes.end(), s) == sizes.end()) sizes.push_back(s), missing = true;
    }
    if (missing && atlas.build(sizes)) upload_atlas();
  }
};

PlotRenderer::PlotRenderer() : impl_(std::make_unique<Impl>()) {}

PlotRenderer::~PlotRenderer() {
  if (impl_->texture) gl::DeleteTextures(1, &impl_->texture);
  if (impl_->vao) gl::DeleteVertexArrays(1, &impl_->vao), gl::DeleteBuffers(1, &impl_->vbo);
}

std::unique_ptr<PlotRenderer> PlotRenderer::create(std::string* error) {
  if (!gl_functions_loaded()) {
    if (error) *error = "PlotRenderer: no GL context (load the entry points first)";
    return nullptr;
  }
  std::unique_ptr<PlotRenderer> r(new PlotRenderer());
  Impl& m = *r->impl_;
  if (!m.program.build("plot.vert", "plot.frag", error)) return nullptr;
  const PlotStyle defaults;
  if (!m.atlas.build({defaults.font_px, defaults.title_font_px}, error)) return nullptr;
  m.upload_atlas();
  gl::GenVertexArrays(1, &m.vao);
  gl::GenBuffers(1, &m.vbo);
  gl::BindVertexArray(m.vao);
  gl::BindBuffer(GL_ARRAY_BUFFER, m.vbo);
  const GLsizei stride = 8 * sizeof(float);
  for (GLuint a = 0; a < 3; ++a) gl::EnableVertexAttribArray(a);
  gl::VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
  gl::VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(2 * sizeof(float)));
  gl::VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(4 * sizeof(float)));
  gl::BindVertexArray(0);
  return r;
}

TextWidth PlotRenderer::text_measure() {
  return [this](std::string_view text, float size_px) {
    impl_->ensure_sizes({size_px});
    return impl_->atlas.text_width(text, size_px);
  };
}

void PlotRenderer::draw(const PlotPrimitives& p) {
  Impl& m = *impl_;
  std::vector<float> sizes;
  for (const PlotItem& item : p.items) {
    if (const auto* t = std::get_if<PlotText>(&item)) sizes.push_back(t->size_px);
  }
  m.ensure_sizes(sizes);
  m.vertices.clear();
  for (const PlotItem& item : p.items) {
    if (const auto* r = std::get_if<PlotRect>(&item)) {
      if (r->outline_px <= 0) {
        m.rect(r->x0, r->y0, r->x1, r->y1, r->colour);
      } else {
        const float w = r->outline_px;
        m.segment({r->x0, r->y0}, {r->x1, r->y0}, w, r->colour);
        m.segment({r->x1, r->y0}, {r->x1, r->y1}, w, r->colour);
        m.segment({r->x1, r->y1}, {r->x0, r->y1}, w, r->colour);
        m.segment({r->x0, r->y1}, {r->x0, r->y0}, w, r->colour);
      }
    } else if (const auto* l = std::get_if<PlotPolyline>(&item)) {
      for (std::size_t k = 0; k + 1 < l->points_px.size(); ++k) m.segment(l->points_px[k], l->points_px[k + 1], l->width_px, l->colour);
    } else {
      m.text(std::get<PlotText>(item));
    }
  }
  const int w = static_cast<int>(std::lround(p.width_px)), h = static_cast<int>(std::lround(p.height_px));
  gl::Viewport(0, 0, w, h);
  gl::ClearColor(p.background.r, p.background.g, p.background.b, p.background.a);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl::Disable(GL_DEPTH_TEST);
  gl::Disable(GL_CULL_FACE);
  gl::Enable(GL_BLEND);
  gl::BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  m.program.use();
  m.program.set("u_viewport_px", Eigen::Vector2f(p.width_px, p.height_px));
  m.program.set("u_atlas", 0);
  gl::ActiveTexture(GL_TEXTURE0);
  gl::BindTexture(GL_TEXTURE_2D, m.texture);
  gl::BindVertexArray(m.vao);
  gl::BindBuffer(GL_ARRAY_BUFFER, m.vbo);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(float)), m.vertices.data(), GL_STREAM_DRAW);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.vertices.size() / 8));
  gl::BindVertexArray(0);
  gl::Disable(GL_BLEND);
}

bool PlotRenderer::render(const PlotPrimitives& p, RgbaImage& out, std::string* error, int samples) {
  const int w = static_cast<int>(std::lround(p.width_px)), h = static_cast<int>(std::lround(p.height_px));
  if (!impl_->target.ensure(w, h, samples, error)) return false;
  impl_->target.bind_for_drawing();
  draw(p);
  out = impl_->target.read_back();
  return true;
}

bool PlotRenderer::render(const PlotSpec& spec, int width_px, int height_px, RgbaImage& out, const PlotStyle& style,
                          std::string* error) {
  return render(layout_plot(spec, static_cast<float>(width_px), static_cast<float>(height_px), style, text_measure()),
                out, error);
}

bool write_plot_png(const PlotSpec& spec, int width_px, int height_px, const std::string& path, std::string* error,
                    const PlotStyle& style) {
  return write_plot_pngs({PlotFile{spec, path}}, width_px, height_px, error, style);
}

bool write_plot_pngs(const std::vector<PlotFile>& files, int width_px, int height_px, std::string* error,
                     const PlotStyle& style) {
  std::unique_ptr<GlContext> context = create_offscreen_context(OffscreenBackend::automatic, error);
  if (!context) return false;
  std::unique_ptr<PlotRenderer> plots = PlotRenderer::create(error);
  if (!plots) return false;
  RgbaImage image;
  for (const PlotFile& f : files)
    if (!plots->render(f.spec, width_px, height_px, image, style, error) || !write_png(image, f.path, error)) return false;
  plots.reset();  // its GL objects go while the context is still current
  return true;
}

}  // namespace sievelab
