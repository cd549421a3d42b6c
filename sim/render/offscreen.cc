#include "sim/render/offscreen.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <png.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "sim/render/camera.h"
#include "sim/world/mujoco_errors.h"

namespace ropras3::sim::render {
namespace {

// What MuJoCo's renderer leaves on that our own drawing (sky, particle batch) must not inherit:
// lighting, blending, fog, culling and textures off, so vertices keep their own colours.
void flat_colour_state() {
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glDisable(GL_FOG);
  glDisable(GL_CULL_FACE);
  glActiveTexture(GL_TEXTURE1);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_TEXTURE_CUBE_MAP);
}

}  // namespace

struct OffscreenRenderer::GlContext {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's window-system framebuffer (unused by mjr)
};

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height,
                                     RenderQuality quality)
    : gl_(std::make_unique<GlContext>()), width_(width), height_(height), quality_(quality) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw std::invalid_argument("render size must be between 1x1 and 8192x8192, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  world::install_mujoco_handlers();
  gl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_->ctx) throw std::runtime_error("OSMesa: could not create an off-screen GL context");
  gl_->buffer.resize(std::size_t(width) * height * 4);
  if (!OSMesaMakeCurrent(gl_->ctx, gl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(gl_->ctx);
    throw std::runtime_error("OSMesa: could not make the off-screen context current");
  }
  // The off-screen framebuffer's size and multisampling come from the model's <visual>;
  // a private copy lets us size it to the request without touching the shared model.
  render_model_ = mj_copyModel(nullptr, model);
  render_model_->vis.global.offwidth = width;
  render_model_->vis.global.offheight = height;
  render_model_->vis.quality.offsamples = quality.multisamples;
  // Boxes are drawn as numquads² quads per face for spot-light shading; one quad per face
  // makes a scene of a thousand particle markers about three times faster on llvmpipe.
  if (!quality.fine_geometry) render_model_->vis.quality.numquads = 1;

  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_makeScene(render_model_, &scene_, 20000);
  mjr_makeContext(render_model_, &context_, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("MuJoCo: the off-screen framebuffer is not supported by OSMesa");
  if (!quality.fine_geometry) {
    // MuJoCo asks for trilinear, anisotropic texture filtering; in software that doubles the
    // cost of a textured floor. Bilinear from the nearest mip level looks the same at video size.
    for (int i = 0; i < context_.ntexture; ++i) {
      if (context_.textureType[i] != mjTEXTURE_2D) continue;
      glBindTexture(GL_TEXTURE_2D, context_.texture[i]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
      glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 1.0f);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
  }
}

OffscreenRenderer::~OffscreenRenderer() {
  if (gl_->ctx) OSMesaMakeCurrent(gl_->ctx, gl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_);
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  if (render_model_) mj_deleteModel(render_model_);
  if (gl_->ctx) OSMesaDestroyContext(gl_->ctx);
}

void OffscreenRenderer::update_scene(const mjModel* model, mjData* data, mjvCamera& camera) {
  markers_.clear();
  mjv_updateScene(model, data, &option_, nullptr, &camera, mjCAT_ALL, &scene_);
  if (!quality_.fine_geometry) {
    // A plane is drawn as a grid with the geom's third size as spacing (0.1 m gives a
    // 50 m floor 250 000 quads); a dozen cells a side light a floor just as well.
    for (int i = 0; i < scene_.ngeom; ++i) {
      mjvGeom& g = scene_.geoms[i];
      if (g.type == mjGEOM_PLANE)
        g.size[2] = std::max(g.size[2], std::max(g.size[0], g.size[1]) / 6);
    }
  }
  scene_.flags[mjRND_SHADOW] = quality_.shadows;
  scene_.flags[mjRND_REFLECTION] = quality_.reflections;
  scene_.flags[mjRND_SKYBOX] = quality_.skybox;
}

int OffscreenRenderer::status_bar_height() const {
  return std::min(height_ / 3, context_.charHeight + 8);
}

std::optional<Eigen::Vector2d> OffscreenRenderer::pixel(const Eigen::Vector3d& point,
                                                        bool status_bar) const {
  const int bar = status_bar ? status_bar_height() : 0;
  auto p = project(scene_, width_, height_ - bar, point);
  if (p) p->y() += bar;
  return p;
}

void OffscreenRenderer::draw(Image& out, const std::string& overlay_text, bool status_bar) {
  OSMesaMakeCurrent(gl_->ctx, gl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_);
  const mjrRect viewport{0, 0, width_, height_};
  const int bar = status_bar ? status_bar_height() : 0;
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const mjrRect world{0, 0, width_, height_ - bar};
  mjr_render(world, &scene_, &context_);
  if (!quality_.skybox) draw_sky(world);
  if (!markers_.empty()) draw_markers(world);
  if (bar > 0) {
    const mjrRect band{0, height_ - bar, width_, bar};
    mjr_rectangle(band, 0.08f, 0.08f, 0.1f, 1.0f);
    // mjr_overlay's translucent box round the text reaches a few pixels past the band; clipped
    // to it, the text leaves the world's pixels (a lit sky shows the overreach) as they were.
    glEnable(GL_SCISSOR_TEST);
    glScissor(band.left, band.bottom, band.width, band.height);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, band, overlay_text.c_str(), nullptr, &context_);
    glDisable(GL_SCISSOR_TEST);
  } else if (!overlay_text.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay_text.c_str(), nullptr, &context_);
  }
  flipped_.resize(std::size_t(width_) * height_ * 3);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &context_);
  // OpenGL's rows run bottom to top; images run top to bottom.
  out.width = width_;
  out.height = height_;
  out.rgb.resize(flipped_.size());
  const std::size_t row = std::size_t(width_) * 3;
  for (int y = 0; y < height_; ++y)
    std::memcpy(&out.rgb[std::size_t(y) * row], &flipped_[std::size_t(height_ - 1 - y) * row], row);
}

void OffscreenRenderer::draw_sky(const mjrRect& viewport) {
  // Only where nothing was drawn: every fragment gets the depth the buffer was cleared to,
  // and passes only where the stored depth still equals it.
  GLfloat clear_depth = 1;
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &clear_depth);
  glViewport(viewport.left, viewport.bottom, viewport.width, viewport.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  flat_colour_state();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_EQUAL);
  glDepthMask(GL_FALSE);
  glDepthRange(clear_depth, clear_depth);
  glBegin(GL_QUADS);
  glColor3fv(quality_.sky_bottom);
  glVertex3f(-1, -1, 0.5f);
  glVertex3f(1, -1, 0.5f);
  glColor3fv(quality_.sky_top);
  glVertex3f(1, 1, 0.5f);
  glVertex3f(-1, 1, 0.5f);
  glEnd();
  // MuJoCo's renderer takes the depth test as it finds it: leave it as MuJoCo set it up.
  glDepthRange(0, 1);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LEQUAL);
}

unsigned visible_faces(const BoxMarker& b, const float eye[3]) {
  static constexpr int kAxis[3] = {2, 0, 1};  // the face pairs' order: z, x, y
  unsigned faces = 0;
  for (int i = 0; i < 3; ++i) {
    const float d = eye[kAxis[i]] - b.pos[kAxis[i]];
    if (d > b.half) faces |= 1u << (2 * i);       // the + face
    if (d < -b.half) faces |= 1u << (2 * i + 1);  // the - face
  }
  return faces;
}

void OffscreenRenderer::draw_markers(const mjrRect& viewport) {
  // The camera mjr_render just used (see camera.cc's project(), which mirrors it).
  const mjvGLCamera c = mjv_averageCamera(&scene_.camera[0], &scene_.camera[1]);
  const double half_h = 0.5 * (c.frustum_top - c.frustum_bottom);
  const double half_w = half_h * double(viewport.width) / double(std::max(viewport.height, 1));
  glViewport(viewport.left, viewport.bottom, viewport.width, viewport.height);
  // mjr_render leaves its depth convention in place: with reversed Z (depth test GEQUAL,
  // cleared to 0) the projection maps near to 1 and far to 0, as MuJoCo's own does.
  GLint depth_func = GL_LEQUAL, clip_depth = 0;
  glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
  glGetIntegerv(GL_CLIP_DEPTH_MODE, &clip_depth);
  glGetError();  // GL_CLIP_DEPTH_MODE is unknown without ARB_clip_control: then 0
  const bool reversed = depth_func == GL_GEQUAL || depth_func == GL_GREATER;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (reversed && clip_depth == GL_ZERO_TO_ONE) {
    glTranslatef(0.0f, 0.0f, 0.5f);
    glScalef(1.0f, 1.0f, -0.5f);
  } else if (reversed) {
    glScalef(1.0f, 1.0f, -1.0f);
  }
  glFrustum(c.frustum_center - half_w, c.frustum_center + half_w, c.frustum_bottom, c.frustum_top,
            c.frustum_near, c.frustum_far);
  const Eigen::Vector3f f = Eigen::Vector3f(c.forward[0], c.forward[1], c.forward[2]).normalized();
  const Eigen::Vector3f u0(c.up[0], c.up[1], c.up[2]);
  const Eigen::Vector3f r = f.cross(u0).normalized();
  const Eigen::Vector3f u = r.cross(f);
  const Eigen::Vector3f eye(c.pos[0], c.pos[1], c.pos[2]);
  // Column-major look-at: rows right, up, -forward; then move the eye to the origin.
  const float view[16] = {r.x(), u.x(), -f.x(), 0, r.y(),       u.y(),       -f.y(),     0,
                          r.z(), u.z(), -f.z(), 0, -r.dot(eye), -u.dot(eye), f.dot(eye), 1};
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(view);

  // Flat faces shaded by their direction as a light from above would (top brightest): reads
  // as the lit boxes they replace without per-vertex lighting.
  static constexpr float kCorner[6][4][3] = {
      {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},       // +z
      {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}},   // -z
      {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}},       // +x
      {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},   // -x
      {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}},       // +y
      {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}};  // -y
  static constexpr float kShade[6] = {1.0f, 0.45f, 0.8f, 0.7f, 0.75f, 0.65f};
  marker_xyz_.resize(markers_.size() * 6 * 4 * 3);
  marker_rgb_.resize(markers_.size() * 6 * 4 * 3);
  float* v = marker_xyz_.data();
  float* col = marker_rgb_.data();
  const float eye_xyz[3] = {eye.x(), eye.y(), eye.z()};
  for (const BoxMarker& b : markers_) {
    const unsigned faces = visible_faces(b, eye_xyz);
    for (int face = 0; face < 6; ++face) {
      // The hidden faces too would be filled and depth-tested by the software rasteriser.
      if (!(faces >> face & 1u)) continue;
      for (int k = 0; k < 4; ++k) {
        for (int a = 0; a < 3; ++a) {
          *v++ = b.pos[a] + b.half * kCorner[face][k][a];
          *col++ = std::min(1.0f, b.rgba[a] * kShade[face]);
        }
      }
    }
  }
  flat_colour_state();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(reversed ? GL_GEQUAL : GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, marker_xyz_.data());
  glColorPointer(3, GL_FLOAT, 0, marker_rgb_.data());
  glDrawArrays(GL_QUADS, 0, GLsizei((v - marker_xyz_.data()) / 3));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void OffscreenRenderer::release() {
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
}

Image OffscreenRenderer::render(const mjModel* model, mjData* data, mjvCamera& camera) {
  Image img;
  update_scene(model, data, camera);
  draw(img);
  return img;
}

void write_png(const Image& image, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write PNG '" + path + "': " + std::strerror(errno));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    throw std::runtime_error("cannot write PNG '" + path + "': libpng failed");
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0)
    throw std::runtime_error("cannot write PNG '" + path + "': close failed");
}

}  // namespace ropras3::sim::render
