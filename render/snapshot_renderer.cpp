#include "render/snapshot_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "core/sim/snapshot.hpp"
#include "render/aperture_marks.hpp"
#include "render/gl_api.hpp"
#include "render/gpu_mesh.hpp"
#include "render/offscreen_target.hpp"
#include "render/particle_filter.hpp"
#include "render/shader_program.hpp"
#include "render/sieve_model.hpp"
#include "render/sphere_batch.hpp"

namespace sievelab {
namespace {

// Up and to the left of the camera (view space), so highlights fall off sphere centres.
const Eigen::Vector3f kLightView = Eigen::Vector3f(-0.35f, 0.45f, 1.0f).normalized();

bool same_geometry(const MeshGeometry& a, const MeshGeometry& b) {
  return a.kind == b.kind && a.aperture_m == b.aperture_m && a.wire_m == b.wire_m &&
         a.bead_diameter_m == b.bead_diameter_m && a.pitch_m == b.pitch_m && a.top_z_m == b.top_z_m &&
         a.bottom_z_m == b.bottom_z_m && a.column_radius_m == b.column_radius_m &&
         a.wave_amplitude_m == b.wave_amplitude_m && a.wave_number_prad == b.wave_number_prad &&
         a.beads_per_side == b.beads_per_side && a.bead_spacing_m == b.bead_spacing_m;
}


// How thick the woven wires look in this frame, in pixels: a wire's diameter laid along x and
// along y at the sieve's centre, the larger of the two projections (infinite for other kinds,
// whose detail does not depend on it).
double wire_px(const Snapshot& s, const Camera& camera, int width_px, int height_px) {
  if (s.mesh.kind != MeshKind::woven) return std::numeric_limits<double>::infinity();
  const float d = static_cast<float>(s.mesh.wire_m);
  const Eigen::Vector2f centre = camera.project_to_pixel({0, 0, 0}, width_px, height_px);
  const float along_x = (camera.project_to_pixel({d, 0, 0}, width_px, height_px) - centre).norm();
  const float along_y = (camera.project_to_pixel({0, d, 0}, width_px, height_px) - centre).norm();
  return std::max(along_x, along_y);
}

// The plane in view space: planes transform with the inverse transpose of the point map.
Eigen::Vector4f plane_in_view(const Camera& camera) {
  return camera.view.inverse().transpose() * camera.clip_plane_world;
}

// Heights count from the mesh top (the mid-plane for mesh kind none, whose top is -inf).
float mesh_top_world_m(const Snapshot& s) {
  return static_cast<float>((std::isfinite(s.mesh.top_z_m) ? s.mesh.top_z_m : 0.0) + s.mesh_z_m);
}

// The dwell map's colours come in this many steps (one draw call each).
constexpr int kDwellSteps = 12;

}  // namespace

FrameScales SnapshotRenderer::scales_for(const Snapshot& s, const RenderOptions& o) {
  FrameScales scales;
  const std::size_t n = std::min({s.x_m.size(), s.y_m.size(), s.z_m.size(), s.radius_m.size()});
  if (o.colour_by == ColourBy::speed) {
    scales.particle_max = o.speed_max_mps;
    if (scales.particle_max <= 0)
      for (std::size_t i = 0; i < std::min(n, s.speed_mps.size()); ++i)
        scales.particle_max = std::max(scales.particle_max, s.speed_mps[i]);
  } else if (o.colour_by == ColourBy::height) {
    scales.particle_max = o.height_max_m;
    const float top = mesh_top_world_m(s);
    if (scales.particle_max <= 0)
      for (std::size_t i = 0; i < n; ++i) scales.particle_max = std::max(scales.particle_max, s.z_m[i] - top);
  }
  if (o.view == ViewPreset::top && !o.camera && o.dwell_colours_in_top_view) {
    float longest = 0;
    for (const ApertureState& a : s.apertures)
      if (a.blocked) longest = std::max(longest, static_cast<float>(a.dwell_s));
    scales.dwell_map = longest > 0;
    scales.dwell_max_s = o.dwell_max_s > 0 ? o.dwell_max_s : longest;
  }
  return scales;
}

struct SnapshotRenderer::Impl {
  ShaderProgram sphere_program, surface_program;
  SphereBatch particles, beads;
  GpuMesh sieve, column;
  // The blocked apertures' marks, one mesh per colour (one: red; the dwell map: kDwellSteps).
  std::array<GpuMesh, kDwellSteps> highlights;
  std::array<Eigen::Vector4f, kDwellSteps> highlight_colours;
  int highlight_groups = 0;
  OffscreenTarget target;
  // What the static buffers were built for.
  bool have_sieve = false;
  bool sieve_closed = false;  // SieveModel::closed
  MeshGeometry sieve_geometry;
  double sieve_clip_m = 0, column_radius_m = 0, column_height_m = 0;
  WireDetail sieve_detail;
  std::vector<SphereInstance> staging;
  std::array<TriangleMesh, kDwellSteps> highlight_staging;

  void update_highlights(const Snapshot& s, const RenderOptions& o, const FrameScales& scales);
  void draw_highlights(const Camera& camera, const Eigen::Matrix4f& model, float alpha) const;

  void update_static(const Snapshot& s, WireDetail detail);
  void update_particles(const Snapshot& s, const RenderOptions& o, const Camera& camera);
  void set_camera(const ShaderProgram& p, const Camera& camera) const;
  void draw_surface(const GpuMesh& mesh, const Camera& camera, const Eigen::Matrix4f& model,
                    const Eigen::Vector4f& colour, bool lit) const;
};

void SnapshotRenderer::Impl::update_static(const Snapshot& s, WireDetail detail) {
  const double clip = sieve_clip_radius_m(s);
  if (!have_sieve || !same_geometry(s.mesh, sieve_geometry) || clip != sieve_clip_m || !(detail == sieve_detail)) {
    const SieveModel model = build_sieve_model(s.mesh, clip, detail);
    sieve.upload(model.surface);
    sieve_closed = model.closed;
    std::vector<SphereInstance> bead_instances;
    for (const Eigen::Vector4f& b : model.beads) bead_instances.push_back({b, Eigen::Vector3f::Zero()});
    beads.upload(bead_instances, GL_STATIC_DRAW);  // coloured and displaced by uniforms
    sieve_geometry = s.mesh;
    sieve_clip_m = clip;
    sieve_detail = detail;
    have_sieve = true;
  }
  const double radius = s.column_diameter_m / 2;
  if (radius != column_radius_m || s.column_height_m != column_height_m) {
    column.upload(build_column_wall(radius, s.column_height_m));
    column_radius_m = radius;
    column_height_m = s.column_height_m;
  }
}

void SnapshotRenderer::Impl::update_particles(const Snapshot& s, const RenderOptions& o, const Camera& camera) {
  const std::size_t n = std::min({s.x_m.size(), s.y_m.size(), s.z_m.size(), s.radius_m.size()});
  const float mesh_top_m = mesh_top_world_m(s);
  const float scale_max = scales_for(s, o).particle_max;
  const float speed_max = scale_max, height_max = scale_max;
  staging.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f centre(s.x_m[i], s.y_m[i], s.z_m[i]);
    // The side cut drops the spheres whose centre lies on the cut-away side.
    if (camera.clip_plane_world.dot(centre.homogeneous()) < 0) continue;
    if (!particle_drawn(s, o, i)) continue;
    Eigen::Vector3f colour;
    switch (o.colour_by) {
      case ColourBy::size_class: {
        const bool small = i < s.size_class.size() && s.size_class[i] == SizeClass::small;
        colour = small ? o.palette.small_particle : o.palette.large_particle;
        break;
      }
      case ColourBy::speed:
        colour = sequential_colour(i < s.speed_mps.size() && speed_max > 0 ? s.speed_mps[i] / speed_max : 0);
        break;
      case ColourBy::height:
        colour = sequential_colour(height_max > 0 ? (s.z_m[i] - mesh_top_m) / height_max : 0);
        break;
    }
    if (o.highlight_plugging && particle_plugs(s, i)) colour = o.palette.blocked_aperture;
    staging.push_back({Eigen::Vector4f(centre.x(), centre.y(), centre.z(), s.radius_m[i]), colour});
  }
  particles.upload(staging);
}

void SnapshotRenderer::Impl::update_highlights(const Snapshot& s, const RenderOptions& o, const FrameScales& scales) {
  highlight_groups = scales.dwell_map ? kDwellSteps : 1;
  for (int g = 0; g < highlight_groups; ++g) {
    highlight_staging[g] = {};
    const Eigen::Vector3f c =
        scales.dwell_map ? sequential_colour((g + 0.5f) / kDwellSteps) : o.palette.blocked_aperture;
    highlight_colours[g] = Eigen::Vector4f(c.x(), c.y(), c.z(), 1);
  }
  const float side = static_cast<float>(s.mesh.aperture_m);
  const auto [z0, z1] = aperture_mark_span_m(s.mesh);
  const float radius = static_cast<float>(sieve_clip_radius_m(s));
  for (const ApertureState& a : s.apertures) {
    if (!a.blocked) continue;
    int g = 0;
    if (scales.dwell_map) {
      const float t = scales.dwell_max_s > 0 ? static_cast<float>(a.dwell_s) / scales.dwell_max_s : 0;
      g = std::clamp(static_cast<int>(t * kDwellSteps), 0, kDwellSteps - 1);
    }
    append_prism(highlight_staging[g], square_in_disc(a.centre_x_m, a.centre_y_m, side, radius), z0, z1);
  }
  for (int g = 0; g < highlight_groups; ++g) highlights[g].upload(highlight_staging[g], GL_STREAM_DRAW);
}

void SnapshotRenderer::Impl::draw_highlights(const Camera& camera, const Eigen::Matrix4f& model, float alpha) const {
  for (int g = 0; g < highlight_groups; ++g) {
    if (highlights[g].empty()) continue;
    Eigen::Vector4f colour = highlight_colours[g];
    colour.w() = alpha;
    draw_surface(highlights[g], camera, model, colour, false);
  }
}

void SnapshotRenderer::Impl::set_camera(const ShaderProgram& p, const Camera& camera) const {
  p.use();
  p.set("u_view", camera.view);
  p.set("u_projection", camera.projection);
  p.set("u_orthographic", camera.orthographic ? 1.0f : 0.0f);
  p.set("u_light_view", kLightView);
  p.set("u_clip_view", plane_in_view(camera));
}

void SnapshotRenderer::Impl::draw_surface(const GpuMesh& mesh, const Camera& camera, const Eigen::Matrix4f& model,
                                          const Eigen::Vector4f& colour, bool lit) const {
  set_camera(surface_program, camera);
  surface_program.set("u_model", model);
  surface_program.set("u_colour", colour);
  surface_program.set("u_lit", lit ? 1.0f : 0.0f);
  // the side cut (shaders/surface.vert writes its distance); only this program clips
  if (camera.cuts()) gl::Enable(GL_CLIP_DISTANCE0);
  mesh.draw();
  gl::Disable(GL_CLIP_DISTANCE0);
}

SnapshotRenderer::SnapshotRenderer() : impl_(std::make_unique<Impl>()) {}
SnapshotRenderer::~SnapshotRenderer() = default;

std::unique_ptr<SnapshotRenderer> SnapshotRenderer::create(std::string* error) {
  if (!gl_functions_loaded()) {
    if (error) *error = "SnapshotRenderer: no GL context (load the entry points first)";
    return nullptr;
  }
  std::unique_ptr<SnapshotRenderer> r(new SnapshotRenderer());
  if (!r->impl_->sphere_program.build("sphere.vert", "sphere.frag", error) ||
      !r->impl_->surface_program.build("surface.vert", "surface.frag", error)) {
    return nullptr;
  }
  return r;
}

// Apertures count inside the column, so the sieve is drawn out to its wall.
double SnapshotRenderer::sieve_clip_radius_m(const Snapshot& s) {
  if (s.column_diameter_m > 0) return s.column_diameter_m / 2;
  return s.mesh.column_radius_m > 0 ? s.mesh.column_radius_m : 0.1;
}

WireDetail SnapshotRenderer::wire_detail(const Snapshot& s, const Camera& camera, int width_px, int height_px) {
  return wire_detail_for(wire_px(s, camera, width_px, height_px));
}

Camera SnapshotRenderer::camera_for(const Snapshot& s, const RenderOptions& o, int width_px, int height_px) {
  if (o.camera) return *o.camera;
  return make_camera(o.view, scene_extent(s), static_cast<float>(width_px) / static_cast<float>(std::max(1, height_px)));
}

void SnapshotRenderer::draw(const Snapshot& s, const RenderOptions& o, int width_px, int height_px, int x0_px,
                            int y0_px) {
  Impl& m = *impl_;
  const Camera camera = camera_for(s, o, width_px, height_px);
  m.update_static(s, wire_detail(s, camera, width_px, height_px));
  m.update_particles(s, o, camera);
  Eigen::Affine3f displacement(Eigen::Translation3f(0, 0, static_cast<float>(s.mesh_z_m)));
  const Eigen::Matrix4f model = displacement.matrix();
  const Eigen::Vector4f mesh_colour(o.palette.mesh.x(), o.palette.mesh.y(), o.palette.mesh.z(), 1);

  gl::Viewport(x0_px, y0_px, width_px, height_px);
  gl::Enable(GL_SCISSOR_TEST);
  gl::Scissor(x0_px, y0_px, width_px, height_px);
  gl::ClearColor(o.palette.background.x(), o.palette.background.y(), o.palette.background.z(), 1);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gl::DepthMask(GL_TRUE);
  gl::Disable(GL_BLEND);
  gl::Disable(GL_CULL_FACE);

  // Opaque: the particles, the sieve's beads, then the sieve. The spheres write their true
  // depth (shaders/sphere.frag), so each of their fragments is shaded before its depth test;
  // the sieve's shader writes none, so where the bed already hides it its fragments are
  // rejected before shading (woven, 844 spheres, llvmpipe: the sieve's shading 17 M -> 5 M
  // instructions a frame, bench/render_probe.cpp). A closed sieve (the woven tubes) hides its
  // back faces unless the side cut opens it: culling them nearly halves the sieve's time.
  m.set_camera(m.sphere_program, camera);
  m.sphere_program.set("u_offset_m", Eigen::Vector3f::Zero().eval());
  m.sphere_program.set("u_uniform_colour", Eigen::Vector4f::Zero().eval());
  m.particles.draw();
  m.sphere_program.set("u_offset_m", Eigen::Vector3f(0, 0, static_cast<float>(s.mesh_z_m)));
  m.sphere_program.set("u_uniform_colour", mesh_colour);
  m.beads.draw();
  const bool cull_sieve = m.sieve_closed && !camera.cuts();
  if (cull_sieve) {
    gl::Enable(GL_CULL_FACE);
    gl::CullFace(GL_BACK);
  }
  m.draw_surface(m.sieve, camera, model, mesh_colour, true);
  gl::Disable(GL_CULL_FACE);

  // Blocked apertures: prisms filling the clear opening through the sieve.
  m.update_highlights(s, o, scales_for(s, o));
  m.draw_highlights(camera, model, 1);

  // Translucent: the column wall, cut away towards the camera (only the far half, seen from
  // inside, is drawn), without writing depth so that it hides nothing behind it.
  gl::Enable(GL_BLEND);
  gl::BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl::DepthMask(GL_FALSE);
  if (o.show_column && s.column_enabled && !m.column.empty()) {
    gl::Enable(GL_CULL_FACE);
    gl::CullFace(GL_FRONT);  // the wall winds counter-clockwise seen from outside: keep the far half
    m.draw_surface(m.column, camera, model, o.palette.column, true);
    gl::Disable(GL_CULL_FACE);
  }
  // Again over the bed (translucent, no depth test), where particles hide the openings.
  const bool top = o.view == ViewPreset::top && !o.camera;
  if (top ? o.blocked_overlay_in_top_view : o.blocked_overlay_in_bed_views) {
    gl::Disable(GL_DEPTH_TEST);
    m.draw_highlights(camera, model, top ? 0.6f : 0.3f);
    gl::Enable(GL_DEPTH_TEST);
  }
  gl::DepthMask(GL_TRUE);
  gl::Disable(GL_BLEND);
  gl::Disable(GL_SCISSOR_TEST);
}

bool SnapshotRenderer::render(const Snapshot& s, const RenderOptions& o, int width_px, int height_px, RgbaImage& out,
                              std::string* error) {
  if (!impl_->target.ensure(width_px, height_px, o.samples, error)) return false;
  impl_->target.bind_for_drawing();
  draw(s, o, width_px, height_px);
  out = impl_->target.read_back();
  return true;
}

bool write_snapshot_png(SnapshotRenderer& renderer, const Snapshot& snapshot, const RenderOptions& options,
                        int width_px, int height_px, const std::string& path, std::string* error) {
  RgbaImage image;
  return renderer.render(snapshot, options, width_px, height_px, image, error) && write_png(image, path, error);
}

}  // namespace sievelab
