// A probe for issue 17's "if a Debian-packaged EGL/OSMesa path is faster, measure it": the same
// MuJoCo frames (a world, a turning camera, render and read back at 640x480) through an OSMesa
// context, as sim/render/offscreen.cc makes, or through an EGL surfaceless context; Mesa picks
// the rasteriser behind either (llvmpipe; GALLIUM_DRIVER=softpipe for the other one Debian
// ships). Not part of the build: gl_context_probe.sh compiles and times it.
// Usage: gl_context_probe WORLD.xml [FRAMES]
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>
#ifdef USE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#else
#include <GL/osmesa.h>
#endif
#include <GL/gl.h>

int main(int argc, char** argv) {
  const int frames = argc > 2 ? atoi(argv[2]) : 300;
  const int W = 640, H = 480;
#ifdef USE_EGL
  auto getdisp = (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  EGLDisplay dpy = getdisp(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (!eglInitialize(dpy, nullptr, nullptr)) {
    fprintf(stderr, "eglInitialize failed (Mesa's EGL: apt-get install libegl-mesa0)\n");
    return 1;
  }
  const EGLint ca[] = {EGL_RED_SIZE,
                       8,
                       EGL_GREEN_SIZE,
                       8,
                       EGL_BLUE_SIZE,
                       8,
                       EGL_ALPHA_SIZE,
                       8,
                       EGL_DEPTH_SIZE,
                       24,
                       EGL_STENCIL_SIZE,
                       8,
                       EGL_RENDERABLE_TYPE,
                       EGL_OPENGL_BIT,
                       EGL_SURFACE_TYPE,
                       EGL_PBUFFER_BIT,
                       EGL_NONE};
  EGLConfig cfg;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, ca, &cfg, 1, &n) || n < 1) {
    fprintf(stderr, "eglChooseConfig\n");
    return 1;
  }
  eglBindAPI(EGL_OPENGL_API);
  EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, nullptr);
  if (!ctx || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    fprintf(stderr, "egl ctx\n");
    return 1;
  }
#else
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  std::vector<unsigned char> buf(W * H * 4);
  if (!OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, W, H)) return 1;
#endif
  char err[1000];
  mjModel* m = mj_loadXML(argv[1], nullptr, err, sizeof err);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  m->vis.global.offwidth = W;
  m->vis.global.offheight = H;
  m->vis.quality.offsamples = 0;
  m->vis.quality.numquads = 1;
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.lookat[0] = 10;
  cam.lookat[1] = 10;
  cam.distance = 15;
  cam.elevation = -65;
  cam.azimuth = 60;
  mjvOption opt;
  mjv_defaultOption(&opt);
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(m, &scn, 20000);
  mjrContext con;
  mjr_defaultContext(&con);
  mjr_makeContext(m, &con, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  if (con.currentBuffer != mjFB_OFFSCREEN) {
    fprintf(stderr, "no offscreen fb\n");
    return 1;
  }
  printf("%s\n", (const char*)glGetString(GL_RENDERER));
  std::vector<unsigned char> rgb(W * H * 3);
  const mjrRect vp{0, 0, W, H};
  timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  unsigned long sum = 0;
  for (int f = 0; f < frames; ++f) {
    cam.azimuth += 0.2;  // a moving view, as a follow camera's
    mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
    for (int i = 0; i < scn.ngeom; ++i)
      if (scn.geoms[i].type == mjGEOM_PLANE) scn.geoms[i].size[2] = 25.0 / 6;
    mjr_render(vp, &scn, &con);
    mjr_readPixels(rgb.data(), nullptr, vp, &con);
    sum += rgb[(f * 7919) % rgb.size()];
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  const double s = (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec);
  printf("%d frames %.2f ms/frame (%lu)\n", frames, 1e3 * s / frames, sum);
  return 0;
}
