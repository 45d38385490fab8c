// Renders small scenes headless and checks the pixels: what is drawn where, in which colour,
// in front of what, and that the same scene gives the same bytes.
#include "engine/render/gl_renderer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <vector>

#include "engine/render/camera.hpp"
#include "engine/render/egl_context.hpp"
#include "engine/render/gl_api.hpp"

namespace pushsim::engine {
namespace {

constexpr int kWidth = 400;
constexpr int kHeight = 300;

struct Pixel {
  int r, g, b;
};

Pixel pixelAt(const ImageRgb8& image, int x, int y) {
  const std::uint8_t* p = image.at(x, y);
  return {p[0], p[1], p[2]};
}

Pixel pixelAt(const ImageRgb8& image, const Eigen::Vector2d& xy) {
  return pixelAt(image, static_cast<int>(xy.x()), static_cast<int>(xy.y()));
}

// colour classes by hue and saturation, robust to the shading of a lit sphere
bool isGrey(Pixel p) {
  const int hi = std::max({p.r, p.g, p.b});
  const int lo = std::min({p.r, p.g, p.b});
  return hi - lo < 16 && hi > 90;
}
bool isGreen(Pixel p) { return p.g > p.r + 50 && p.g > p.b + 50; }
bool isOrange(Pixel p) { return p.r > 150 && p.g > 60 && p.g < p.r - 50 && p.b < p.g - 30; }
bool isMagenta(Pixel p) { return p.r > 130 && p.g < 70 && p.b > 60 && p.b < p.r; }
bool isBlue(Pixel p) { return p.b > p.r + 50 && p.b > p.g + 30; }
bool isRed(Pixel p) { return p.r > 100 && p.r > p.g + 60 && p.r > p.b + 60; }
// red in light or in shade
bool isReddish(Pixel p) { return p.r > 50 && p.r > 2 * p.g + 20 && p.r > 2 * p.b + 20; }

struct Component {
  int pixels = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};

// 4-connected regions of pixels in the class, ignoring specks from edge blending
std::vector<Component> components(const ImageRgb8& image, const std::function<bool(Pixel)>& in,
                                  int min_pixels = 12) {
  std::vector<int> label(static_cast<std::size_t>(image.width) * image.height, -1);
  std::vector<Component> found;
  std::vector<std::pair<int, int>> stack;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * image.width + x;
      if (label[k] >= 0 || !in(pixelAt(image, x, y))) continue;
      Component c;
      label[k] = 1;
      stack.emplace_back(x, y);
      while (!stack.empty()) {
        const auto [cx, cy] = stack.back();
        stack.pop_back();
        ++c.pixels;
        c.centroid += Eigen::Vector2d(cx + 0.5, cy + 0.5);
        const int nx[4] = {cx + 1, cx - 1, cx, cx};
        const int ny[4] = {cy, cy, cy + 1, cy - 1};
        for (int i = 0; i < 4; ++i) {
          if (nx[i] < 0 || ny[i] < 0 || nx[i] >= image.width || ny[i] >= image.height) continue;
          const std::size_t kk = static_cast<std::size_t>(ny[i]) * image.width + nx[i];
          if (label[kk] >= 0 || !in(pixelAt(image, nx[i], ny[i]))) continue;
          label[kk] = 1;
          stack.emplace_back(nx[i], ny[i]);
        }
      }
      if (c.pixels >= min_pixels) {
        c.centroid /= c.pixels;
        found.push_back(c);
      }
    }
  }
  return found;
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

const Rgba kWallBlue{0.15f, 0.30f, 0.85f, 1.0f};

// a wall facing -y at y = 1, seen face-on, with candidate spheres on it in a row
Scene wallScene() {
  Scene scene;
  scene.camera.p_WEye = Eigen::Vector3d(0.0, -2.0, 1.0);
  scene.camera.p_WTarget = Eigen::Vector3d(0.0, 1.0, 1.0);
  scene.ground = makeGround(0.0, 20.0, 0.5);
  scene.ground->color = Rgba{0.12f, 0.12f, 0.12f, 1.0f};
  scene.walls.push_back(makeBox(Eigen::Vector3d(8.0, 0.1, 4.0), at(0.0, 1.05, 2.0), kWallBlue));
  scene.style.candidate_radius = 0.08;
  const std::array<CandidateState, 8> states = {
      CandidateState::Available, CandidateState::Reachable, CandidateState::Chosen,
      CandidateState::Available, CandidateState::InContact, CandidateState::Reachable,
      CandidateState::Chosen,    CandidateState::Available};
  for (std::size_t i = 0; i < states.size(); ++i) {
    SceneCandidate c;
    c.p_W = Eigen::Vector3d(-1.05 + 0.3 * static_cast<double>(i), 1.0, i % 2 == 0 ? 1.2 : 0.8);
    c.n_W = -Eigen::Vector3d::UnitY();
    c.state = states[i];
    scene.candidates.push_back(c);
  }
  return scene;
}

class GlRendererTest : public ::testing::Test {
 protected:
  EglContext context;
  GlRenderer renderer;
};

TEST_F(GlRendererTest, WallHasItsColourWhereItProjects) {
  const Scene scene = wallScene();
  const ImageRgb8 image = renderer.renderImage(scene, kWidth, kHeight);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  // wall points between and away from the spheres
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.0, 1.0, 1.0), Eigen::Vector3d(-1.2, 1.0, 1.7),
                                   Eigen::Vector3d(1.2, 1.0, 0.4)}) {
    const auto xy = projectToPixel(scene.camera, kWidth, kHeight, p);
    ASSERT_TRUE(xy);
    const Pixel px = pixelAt(image, *xy);
    EXPECT_TRUE(isBlue(px)) << "at " << xy->transpose() << ": " << px.r << " " << px.g << " " << px.b;
  }
  // the ground below the wall is not the wall's colour
  const auto ground = projectToPixel(scene.camera, kWidth, kHeight, Eigen::Vector3d(0.5, 0.85, 0.0));
  ASSERT_TRUE(ground);
  ASSERT_LT(ground->y(), kHeight);
  EXPECT_FALSE(isBlue(pixelAt(image, *ground)));
}

TEST_F(GlRendererTest, CandidateSpheresAreFoundByColourWithTheirCountAndPlace) {
  const Scene scene = wallScene();
  const ImageRgb8 image = renderer.renderImage(scene, kWidth, kHeight);
  std::map<CandidateState, std::function<bool(Pixel)>> masks = {
      {CandidateState::Available, isGrey},
      {CandidateState::Reachable, isGreen},
      {CandidateState::Chosen, isOrange},
      {CandidateState::InContact, isMagenta}};
  for (const auto& [state, mask] : masks) {
    std::vector<Eigen::Vector2d> expected;
    for (const SceneCandidate& c : scene.candidates) {
      if (c.state == state) expected.push_back(*projectToPixel(scene.camera, kWidth, kHeight, c.p_W));
    }
    const std::vector<Component> found = components(image, mask);
    ASSERT_EQ(found.size(), expected.size()) << "state " << static_cast<int>(state);
    // every sphere of the state is one blob centred where the candidate projects
    for (const Eigen::Vector2d& e : expected) {
      double best = 1e9;
      for (const Component& c : found) best = std::min(best, (c.centroid - e).norm());
      EXPECT_LT(best, 4.0) << "state " << static_cast<int>(state) << " at " << e.transpose();
    }
  }
}

TEST_F(GlRendererTest, FrameIsNotBlank) {
  const ImageRgb8 image = renderer.renderImage(wallScene(), kWidth, kHeight);
  std::map<int, int> histogram;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Pixel p = pixelAt(image, x, y);
      ++histogram[(p.r / 16) * 256 + (p.g / 16) * 16 + p.b / 16];
    }
  }
  EXPECT_GT(histogram.size(), 20u);
  // most pixels differ from a frame with nothing in it but the sky
  Scene empty;
  empty.ground.reset();
  const ImageRgb8 sky = renderer.renderImage(empty, kWidth, kHeight);
  int differing = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    if (std::abs(image.rgb[i] - sky.rgb[i]) + std::abs(image.rgb[i + 1] - sky.rgb[i + 1]) +
            std::abs(image.rgb[i + 2] - sky.rgb[i + 2]) > 30) {
      ++differing;
    }
  }
  EXPECT_GT(differing, kWidth * kHeight * 9 / 10);
}

TEST_F(GlRendererTest, NearBoxOccludesFarBoxWhateverTheDrawOrder) {
  Scene scene;
  scene.ground.reset();
  scene.camera.p_WEye = Eigen::Vector3d(-3.0, 0.0, 1.0);
  scene.camera.p_WTarget = Eigen::Vector3d(0.0, 0.0, 1.0);
  const SceneGeometry near_box =
      makeBox(Eigen::Vector3d(0.3, 0.3, 0.3), at(-1.0, 0.0, 1.0), Rgba{0.9f, 0.1f, 0.1f, 1.0f});
  const SceneGeometry far_box =
      makeBox(Eigen::Vector3d(0.3, 1.5, 1.5), at(1.0, 0.0, 1.0), Rgba{0.1f, 0.2f, 0.9f, 1.0f});
  const Eigen::Vector2d centre(kWidth / 2.0, kHeight / 2.0);
  const auto rim = projectToPixel(scene.camera, kWidth, kHeight, Eigen::Vector3d(0.85, 0.5, 1.0));
  ASSERT_TRUE(rim);
  for (bool near_first : {true, false}) {
    scene.bodies = near_first ? std::vector<SceneGeometry>{near_box, far_box}
                              : std::vector<SceneGeometry>{far_box, near_box};
    const ImageRgb8 image = renderer.renderImage(scene, kWidth, kHeight);
    EXPECT_TRUE(isRed(pixelAt(image, centre))) << "near box drawn first: " << near_first;
    EXPECT_TRUE(isBlue(pixelAt(image, *rim))) << "near box drawn first: " << near_first;
  }
}

TEST_F(GlRendererTest, SameSceneGivesIdenticalBytes) {
  Scene scene = wallScene();
  scene.overlay_lines = {"t = 1.234 s", "push 150 N"};
  SceneArrow push;
  push.p_W = Eigen::Vector3d(0.0, 0.5, 1.0);
  push.f_W = Eigen::Vector3d(0.0, 150.0, 0.0);
  push.label = formatForce(150.0);
  scene.push_arrows.push_back(push);
  scene.p_WCom = Eigen::Vector3d(0.0, 0.2, 0.8);
  const ImageRgb8 first = renderer.renderImage(scene, kWidth, kHeight);
  const ImageRgb8 second = renderer.renderImage(scene, kWidth, kHeight);
  EXPECT_TRUE(first.rgb == second.rgb);
  // a fresh renderer draws the same bytes too
  GlRenderer other;
  const ImageRgb8 third = other.renderImage(scene, kWidth, kHeight);
  EXPECT_TRUE(first.rgb == third.rgb);
  // and a changed scene does not
  scene.candidates[0].state = CandidateState::InContact;
  const ImageRgb8 changed = renderer.renderImage(scene, kWidth, kHeight);
  EXPECT_FALSE(first.rgb == changed.rgb);
}

TEST_F(GlRendererTest, FloatingBoxCastsAShadowOnTheGround) {
  Scene scene;
  scene.light.towards_light_W = Eigen::Vector3d::UnitZ();
  scene.camera = orbitCamera(Eigen::Vector3d(0.0, 0.0, 0.0), -60.0, 40.0, 3.0);
  scene.ground->color = Rgba{0.6f, 0.6f, 0.6f, 1.0f};
  scene.ground->grid_cell = 0.0;
  scene.bodies.push_back(
      makeBox(Eigen::Vector3d(0.6, 0.6, 0.1), at(0.0, 0.0, 0.8), Rgba{0.8f, 0.8f, 0.2f, 1.0f}));
  const ImageRgb8 image = renderer.renderImage(scene, kWidth, kHeight);
  auto luminance = [&](const Eigen::Vector3d& p) {
    const Pixel px = pixelAt(image, *projectToPixel(scene.camera, kWidth, kHeight, p));
    return 0.3 * px.r + 0.6 * px.g + 0.1 * px.b;
  };
  const double shadowed = luminance(Eigen::Vector3d(0.0, 0.0, 0.0));
  const double lit = luminance(Eigen::Vector3d(0.0, 0.7, 0.0));
  EXPECT_LT(shadowed, 0.8 * lit) << "shadowed " << shadowed << ", lit " << lit;

  // without shadows the same point is as bright as its lit neighbour
  GlRendererDef def;
  def.shadows = false;
  GlRenderer flat(def);
  const ImageRgb8 unshadowed = flat.renderImage(scene, kWidth, kHeight);
  const Pixel a = pixelAt(unshadowed, *projectToPixel(scene.camera, kWidth, kHeight, Eigen::Vector3d(0.0, 0.0, 0.0)));
  const Pixel b = pixelAt(unshadowed, *projectToPixel(scene.camera, kWidth, kHeight, Eigen::Vector3d(0.0, 0.7, 0.0)));
  EXPECT_NEAR(a.g, b.g, 6);
}

TEST_F(GlRendererTest, AntiAliasingBlendsEdges) {
  Scene scene;
  scene.ground.reset();
  scene.sky_top = scene.sky_horizon = Rgba{0.0f, 0.0f, 0.0f, 1.0f};
  scene.light.ambient = 0.0f;
  scene.light.towards_light_W = Eigen::Vector3d(-1.0, 0.0, 0.0);
  scene.camera.p_WEye = Eigen::Vector3d(-3.0, 0.0, 1.0);
  scene.camera.p_WTarget = Eigen::Vector3d(0.0, 0.0, 1.0);
  Eigen::Isometry3d tilted = at(0.0, 0.0, 1.0);
  tilted.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  scene.bodies.push_back(makeBox(Eigen::Vector3d(0.1, 1.0, 1.0), tilted, Rgba{1.0f, 1.0f, 1.0f, 1.0f}));
  scene.bodies.back().casts_shadow = false;
  auto partial_pixels = [](const ImageRgb8& image) {
    int n = 0;
    for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
      if (image.rgb[i] > 30 && image.rgb[i] < 200) ++n;
    }
    return n;
  };
  GlRendererDef def;
  def.antialiasing = AntiAliasing::None;
  GlRenderer aliased(def);
  def.antialiasing = AntiAliasing::Msaa4;
  GlRenderer multisampled(def);
  const ImageRgb8 hard_image = aliased.renderImage(scene, kWidth, kHeight);
  const ImageRgb8 filtered_image = renderer.renderImage(scene, kWidth, kHeight);
  const int hard = partial_pixels(hard_image);
  const int filtered = partial_pixels(filtered_image);
  ASSERT_GE(multisampled.msaaSamples(), 2);
  const int msaa = partial_pixels(multisampled.renderImage(scene, kWidth, kHeight));
  // the tilted square has about 4 * 150 edge pixels
  EXPECT_LT(hard, 20);
  EXPECT_GT(filtered, 250);
  EXPECT_GT(msaa, 300);
  // the filter leaves flat areas alone: the square's centre and the background are exact
  EXPECT_EQ(pixelAt(filtered_image, kWidth / 2, kHeight / 2).r, pixelAt(hard_image, kWidth / 2, kHeight / 2).r);
  EXPECT_EQ(pixelAt(filtered_image, 5, 5).r, pixelAt(hard_image, 5, 5).r);
}

TEST_F(GlRendererTest, OverlayTextIsDrawnTopLeft) {
  Scene scene = wallScene();
  auto white_pixels = [](const ImageRgb8& image) {
    int n = 0;
    for (int y = 0; y < 60; ++y) {
      for (int x = 0; x < 200; ++x) {
        const Pixel p = pixelAt(image, x, y);
        if (p.r > 230 && p.g > 230 && p.b > 230) ++n;
      }
    }
    return n;
  };
  EXPECT_EQ(white_pixels(renderer.renderImage(scene, kWidth, kHeight)), 0);
  scene.overlay_lines = {"t = 2.500 s", "LQR balance"};
  EXPECT_GT(white_pixels(renderer.renderImage(scene, kWidth, kHeight)), 100);
}

TEST_F(GlRendererTest, MeshFileIsDrawnWhereItIsPlaced) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "render_mesh";
  std::filesystem::create_directories(dir);
  const std::filesystem::path obj = dir / "tetra.obj";
  {
    std::ofstream out(obj);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  }
  Scene scene;
  scene.ground.reset();
  scene.camera = orbitCamera(Eigen::Vector3d(0.0, 0.0, 0.0), -30.0, 20.0, 3.0);
  scene.bodies.push_back(makeMesh(obj.string(), Eigen::Vector3d::Constant(0.5),
                                  at(-0.1, -0.1, -0.1), Rgba{0.9f, 0.1f, 0.1f, 1.0f}));
  const ImageRgb8 image = renderer.renderImage(scene, kWidth, kHeight);
  const std::vector<Component> red = components(image, isReddish);
  ASSERT_EQ(red.size(), 1u);
  // the solid's centroid projects inside its silhouette, and the silhouette spans the
  // projected vertices
  const Eigen::Isometry3d X = scene.bodies[0].X_WG;
  const auto centroid = projectToPixel(scene.camera, kWidth, kHeight, X * Eigen::Vector3d::Constant(0.125));
  EXPECT_TRUE(isReddish(pixelAt(image, *centroid)));
  Eigen::AlignedBox2d expected;
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 0, 0),
                                   Eigen::Vector3d(0, 0.5, 0), Eigen::Vector3d(0, 0, 0.5)}) {
    expected.extend(*projectToPixel(scene.camera, kWidth, kHeight, X * v));
  }
  Eigen::AlignedBox2d drawn;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (isReddish(pixelAt(image, x, y))) drawn.extend(Eigen::Vector2d(x + 0.5, y + 0.5));
    }
  }
  EXPECT_LT((drawn.min() - expected.min()).cwiseAbs().maxCoeff(), 3.0);
  EXPECT_LT((drawn.max() - expected.max()).cwiseAbs().maxCoeff(), 3.0);
}

TEST_F(GlRendererTest, MissingMeshIsAnErrorNamingTheFile) {
  Scene scene = wallScene();
  scene.bodies.push_back(makeMesh("/nonexistent/pushsim/l_thigh.stl", Eigen::Vector3d::Ones(),
                                  Eigen::Isometry3d::Identity(), Rgba{}));
  try {
    renderer.render(scene, kWidth, kHeight);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/pushsim/l_thigh.stl"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(renderer.preloadMesh("/nonexistent/pushsim/l_thigh.stl"), std::runtime_error);
  // the renderer is still usable afterwards
  const ImageRgb8 image = renderer.renderImage(wallScene(), kWidth, kHeight);
  EXPECT_TRUE(isBlue(pixelAt(image, kWidth / 2, kHeight / 2 - 20)));
}

TEST_F(GlRendererTest, RendersIntoAnotherFramebufferAsIntoItsOwn) {
  const Scene scene = wallScene();
  // the edge filter runs on read back, so compare without it
  GlRendererDef def;
  def.antialiasing = AntiAliasing::None;
  GlRenderer unfiltered(def);
  const ImageRgb8 own = unfiltered.renderImage(scene, kWidth, kHeight);
  GLuint fbo = 0;
  GLuint color = 0;
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kWidth, kHeight);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  unfiltered.renderToFramebuffer(scene, fbo, kWidth, kHeight);
  GLint bound = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
  EXPECT_EQ(static_cast<GLuint>(bound), fbo);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kWidth) * kHeight * 4);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  int mismatches = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* gl = rgba.data() + (static_cast<std::size_t>(kHeight - 1 - y) * kWidth + x) * 4;
      const std::uint8_t* mine = own.at(x, y);
      if (gl[0] != mine[0] || gl[1] != mine[1] || gl[2] != mine[2]) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteRenderbuffers(1, &color);
  glDeleteFramebuffers(1, &fbo);
}

TEST(GlRendererWindow, RendersIntoTheDefaultFramebufferOfAWindowLikeContext) {
  // a pbuffer stands in for the GUI's window: framebuffer 0 belongs to the surface
  EglContextDef context_def;
  context_def.pbuffer_width = kWidth;
  context_def.pbuffer_height = kHeight;
  EglContext window(context_def);
  GlRendererDef def;
  def.antialiasing = AntiAliasing::None;
  GlRenderer renderer(def);
  const Scene scene = wallScene();
  const ImageRgb8 own = renderer.renderImage(scene, kWidth, kHeight);
  renderer.renderToFramebuffer(scene, 0, kWidth, kHeight);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kWidth) * kHeight * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  int mismatches = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* gl = rgba.data() + (static_cast<std::size_t>(kHeight - 1 - y) * kWidth + x) * 4;
      const std::uint8_t* mine = own.at(x, y);
      if (gl[0] != mine[0] || gl[1] != mine[1] || gl[2] != mine[2]) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST_F(GlRendererTest, RejectsBadSizes) {
  EXPECT_THROW(renderer.render(wallScene(), 0, 100), std::invalid_argument);
  EXPECT_THROW(renderer.render(wallScene(), 100, -1), std::invalid_argument);
  ImageRgb8 image;
  GlRenderer fresh;
  EXPECT_THROW(fresh.readRgb(image), std::logic_error);
}

TEST_F(GlRendererTest, FrameTakesAFewDrawCallsWhateverTheShapeCount) {
  Scene scene = wallScene();
  renderer.render(scene, kWidth, kHeight);
  const RenderStats few = renderer.stats();
  // wall + ground + 8 candidate spheres
  EXPECT_EQ(few.instances, 10);
  for (int i = 0; i < 200; ++i) {
    scene.bodies.push_back(makeSphere(0.01, Eigen::Vector3d(0.01 * i, 0.0, 1.0), Rgba{}));
  }
  renderer.render(scene, kWidth, kHeight);
  const RenderStats many = renderer.stats();
  EXPECT_EQ(many.instances, 210);
  EXPECT_EQ(many.draw_calls, few.draw_calls);
  EXPECT_LE(many.draw_calls, 8);
  EXPECT_GT(many.triangles, few.triangles + 200 * 100);
}

TEST_F(GlRendererTest, BoxInFrontOfTheWallShadowsIt) {
  Scene scene = wallScene();
  scene.candidates.clear();
  // light from the camera's side, slightly from above
  scene.light.towards_light_W = Eigen::Vector3d(0.0, -1.0, 0.6).normalized();
  scene.bodies.push_back(makeBox(Eigen::Vector3d(0.3, 0.3, 0.3), at(0.0, 0.5, 1.2), Rgba{0.9f, 0.9f, 0.1f, 1.0f}));
  const ImageRgb8 image = renderer.renderImage(scene, kWidth, kHeight);
  // the box's shadow on the wall lies below and behind it along the light
  const Eigen::Vector3d towards = scene.light.towards_light_W;
  const Eigen::Vector3d shadow = Eigen::Vector3d(0.0, 0.5, 1.2) - towards * (0.5 / -towards.y()) * 1.0;
  const Pixel dark = pixelAt(image, *projectToPixel(scene.camera, kWidth, kHeight,
                                                      Eigen::Vector3d(shadow.x(), 1.0, shadow.z())));
  const Pixel lit = pixelAt(image, *projectToPixel(scene.camera, kWidth, kHeight, Eigen::Vector3d(1.0, 1.0, 1.5)));
  EXPECT_TRUE(isBlue(dark));
  EXPECT_LT(dark.b, 0.8 * lit.b) << "shadowed " << dark.b << ", lit " << lit.b;
}


// A fixed camera reuses the walls, ground and sky of the frames before, and restores only
// where the frame before drew over them: every frame must still be the one drawn from
// scratch, with the moving box's shadows on the cached ground and wall, the wall's shadow on
// the ground, text and labels that come and go, and a changed camera, light or wall must not
// be served from the cache.
TEST_F(GlRendererTest, BackgroundCacheGivesTheFramesDrawnFromScratch) {
  struct Step {
    double box_x;          // [m]
    bool other_camera;
    bool other_light;
    bool other_wall;
    bool expect_cached;
  };
  const std::vector<Step> steps = {
      {-0.4, false, false, false, false},  // first frame
      {-0.2, false, false, false, false},  // same view twice: the cache is filled
      {0.0, false, false, false, true},
      {0.2, false, false, false, true},
      {0.2, true, false, false, false},    // the camera moved
      {0.3, false, false, false, true},    // back to the cached view
      {0.3, false, true, false, false},    // the sun moved
      {0.4, false, true, false, false},
      {0.5, false, true, false, true},
      {-0.6, false, true, false, true},    // a jump
      {0.5, false, true, true, false},     // the wall changed colour
      {0.5, false, true, true, false},
      {-0.2, false, true, true, true},
  };
  auto sceneOf = [](const Step& step, std::size_t k) {
    Scene scene = wallScene();
    // seen from above, ground and wall, and no markers but the box's: the shadows fall
    // where nothing else is drawn
    scene.candidates.clear();
    scene.camera.p_WEye = Eigen::Vector3d(0.0, -2.5, 1.8);
    scene.camera.p_WTarget = Eigen::Vector3d(0.0, 0.5, 0.4);
    // the other sun shines from behind the wall, low from the side: the wall's shadow falls
    // on the ground in view, and the box's beside the box, where nothing else is drawn
    scene.light.towards_light_W = step.other_light ? Eigen::Vector3d(0.6, 0.15, 0.8) : Eigen::Vector3d(-0.3, -1.0, 0.6);
    if (step.other_camera) scene.camera.p_WEye = Eigen::Vector3d(0.5, -2.5, 1.6);
    if (step.other_wall) scene.walls[0].color = Rgba{0.8f, 0.3f, 0.2f, 1.0f};
    const Eigen::Vector3d p_WBox = step.other_light ? Eigen::Vector3d(step.box_x, 0.0, 0.5) : Eigen::Vector3d(step.box_x, 0.5, 1.0);
    scene.bodies.push_back(makeBox(Eigen::Vector3d(0.3, 0.3, 0.3), at(p_WBox.x(), p_WBox.y(), p_WBox.z()), Rgba{0.9f, 0.9f, 0.1f, 1.0f}));
    scene.p_WCom = Eigen::Vector3d(step.box_x, 0.5, 1.0);
    SceneFootstep footstep;
    footstep.X_WF = at(step.box_x, 0.2, 0.0);
    scene.footsteps.push_back(footstep);
    scene.overlay_lines = {"x = " + std::to_string(step.box_x)};
    for (std::size_t i = 0; i < k % 3; ++i) scene.overlay_lines.push_back("a longer line of text, number " + std::to_string(i));
    if (k % 2 == 0) {
      SceneArrow push;
      push.p_W = Eigen::Vector3d(step.box_x, 0.3, 1.2);
      push.f_W = Eigen::Vector3d(0.0, 100.0 + 10.0 * static_cast<double>(k), 0.0);
      push.label = formatForce(push.f_W.norm());
      scene.push_arrows.push_back(push);
    }
    return scene;
  };
  for (AntiAliasing aa : {AntiAliasing::EdgeFilter, AntiAliasing::Msaa4}) {
    GlRendererDef cached_def;
    cached_def.antialiasing = aa;
    GlRendererDef scratch_def = cached_def;
    scratch_def.cache_background = false;
    GlRenderer cached(cached_def);
    GlRenderer scratch(scratch_def);
    std::vector<std::uint8_t> previous;
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const Scene scene = sceneOf(steps[k], k);
      const ImageRgb8 a = cached.renderImage(scene, kWidth, kHeight);
      EXPECT_EQ(cached.stats().background_cached, steps[k].expect_cached) << "frame " << k;
      const ImageRgb8 b = scratch.renderImage(scene, kWidth, kHeight);
      EXPECT_FALSE(scratch.stats().background_cached);
      EXPECT_TRUE(a.rgb == b.rgb) << "frame " << k << (aa == AntiAliasing::Msaa4 ? ", MSAA" : "");
      // every frame shows something new (the box moved or the view changed)
      EXPECT_FALSE(a.rgb == previous) << "frame " << k;
      previous = a.rgb;
    }
  }
}

}  // namespace
}  // namespace pushsim::engine
