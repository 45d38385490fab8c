#include "engine/render/draw_list.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace pushsim::engine {
namespace {

// markers lie slightly above the ground, each kind at its own height so coplanar discs
// never z-fight: the smaller a disc, the higher it sits
constexpr double kLineLift = 0.002;  // [m]

Eigen::Matrix3d rotationZTo(const Eigen::Vector3d& direction) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), direction)
      .toRotationMatrix();
}

Rgba opaque(Rgba c) {
  c.a = 1.0f;
  return c;
}

DrawInstance makeInstance(PrimitiveMesh mesh, const Eigen::Matrix<float, 3, 4>& M_WL, Rgba color,
                          bool casts_shadow) {
  DrawInstance instance;
  instance.primitive = mesh;
  instance.M_WL = M_WL;
  instance.color = color;
  instance.casts_shadow = casts_shadow;
  return instance;
}

void addGeometry(const SceneGeometry& g, std::vector<DrawInstance>& pass) {
  const Eigen::Matrix3d R = g.X_WG.linear();
  const Eigen::Vector3d p = g.X_WG.translation();
  DrawInstance base;
  base.color = g.color;
  base.casts_shadow = g.casts_shadow;
  base.grid_cell = static_cast<float>(g.grid_cell);
  switch (g.kind) {
    case GeometryKind::Box:
      base.primitive = PrimitiveMesh::Box;
      base.M_WL = unitMeshMatrix(R, g.box_size, p);
      pass.push_back(base);
      return;
    case GeometryKind::Plane:
      base.primitive = PrimitiveMesh::Quad;
      base.M_WL = unitMeshMatrix(R, Eigen::Vector3d(g.box_size.x(), g.box_size.y(), 1.0), p);
      pass.push_back(base);
      return;
    case GeometryKind::Sphere:
      base.primitive = PrimitiveMesh::Sphere;
      base.grid_cell = 0.0f;
      base.M_WL = unitMeshMatrix(R, Eigen::Vector3d::Constant(g.radius), p);
      pass.push_back(base);
      return;
    case GeometryKind::Cylinder:
      base.primitive = PrimitiveMesh::Cylinder;
      base.grid_cell = 0.0f;
      base.M_WL = unitMeshMatrix(R, Eigen::Vector3d(g.radius, g.radius, g.length), p);
      pass.push_back(base);
      return;
    case GeometryKind::Capsule: {
      // a cylinder between two spheres: all three are already instanced primitives
      base.grid_cell = 0.0f;
      base.primitive = PrimitiveMesh::Cylinder;
      base.M_WL = unitMeshMatrix(R, Eigen::Vector3d(g.radius, g.radius, g.length), p);
      pass.push_back(base);
      base.primitive = PrimitiveMesh::Sphere;
      for (double side : {-0.5, 0.5}) {
        base.M_WL = unitMeshMatrix(R, Eigen::Vector3d::Constant(g.radius),
                                   p + side * g.length * R.col(2));
        pass.push_back(base);
      }
      return;
    }
    case GeometryKind::Mesh:
      base.mesh_path = &g.mesh_path;
      base.grid_cell = 0.0f;
      base.M_WL = unitMeshMatrix(R, g.mesh_scale, p);
      pass.push_back(base);
      return;
  }
}

void addSphere(const Eigen::Vector3d& centre, double radius, Rgba color, float emissive,
               bool casts_shadow, std::vector<DrawInstance>& pass) {
  DrawInstance instance =
      makeInstance(PrimitiveMesh::Sphere,
                   unitMeshMatrix(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Constant(radius),
                                  centre),
                   color, casts_shadow);
  instance.emissive = emissive;
  pass.push_back(instance);
}

// a cylinder from a to b; false (and nothing added) when the segment is degenerate
bool addSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, Rgba color,
                float emissive, bool casts_shadow, std::vector<DrawInstance>& pass) {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  if (!(length > 1e-9)) return false;
  DrawInstance instance = makeInstance(
      PrimitiveMesh::Cylinder,
      unitMeshMatrix(rotationZTo(d / length), Eigen::Vector3d(radius, radius, length),
                     0.5 * (a + b)),
      color, casts_shadow);
  instance.emissive = emissive;
  pass.push_back(instance);
  return true;
}

// an open polyline of cylinders with spheres at the joints, so corners look round
void addPolyline(const std::vector<Eigen::Vector3d>& points, bool closed, double radius,
                 Rgba color, std::vector<DrawInstance>& pass) {
  const std::size_t n = points.size();
  if (n < 2) return;
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    addSegment(points[i], points[(i + 1) % n], radius, color, 0.3f, false, pass);
  }
  for (std::size_t i = 0; i < n; ++i) {
    addSphere(points[i], radius, color, 0.3f, false, pass);
    pass.back().min_radius_px = 1.5f;
  }
}

// a flat disc on the ground whose top is `lift` above it
void addDisc(const Eigen::Vector3d& p_W, double ground_z, double radius, double lift, Rgba color,
             std::vector<DrawInstance>& pass) {
  DrawInstance instance = makeInstance(
      PrimitiveMesh::Cylinder,
      unitMeshMatrix(Eigen::Matrix3d::Identity(), Eigen::Vector3d(radius, radius, lift),
                     Eigen::Vector3d(p_W.x(), p_W.y(), ground_z + 0.5 * lift)),
      color, false);
  instance.emissive = 0.35f;
  pass.push_back(instance);
}

// shaft and cone head from tail to tip; the head is at most 35 % of the arrow
void addArrow(const Eigen::Vector3d& tail, const Eigen::Vector3d& tip, double radius, Rgba color,
              std::vector<DrawInstance>& pass) {
  const Eigen::Vector3d d = tip - tail;
  const double length = d.norm();
  if (!(length > 1e-6)) return;
  const Eigen::Vector3d u = d / length;
  const double head_length = std::min(0.35 * length, 7.0 * radius);
  const double head_radius = 2.4 * radius;
  const Eigen::Vector3d head_base = tip - head_length * u;
  addSegment(tail, head_base, radius, color, 0.1f, true, pass);
  const Eigen::Matrix3d R = rotationZTo(u);
  DrawInstance head = makeInstance(
      PrimitiveMesh::Cone,
      unitMeshMatrix(R, Eigen::Vector3d(head_radius, head_radius, head_length), head_base), color,
      true);
  head.emissive = 0.1f;
  pass.push_back(head);
}

Rgba candidateColor(const SceneStyle& style, CandidateState state) {
  switch (state) {
    case CandidateState::Available: return style.available;
    case CandidateState::Reachable: return style.reachable;
    case CandidateState::Chosen: return style.chosen;
    case CandidateState::InContact: return style.in_contact;
  }
  return style.available;
}

void addGeometryByAlpha(const SceneGeometry& g, DrawList& out) {
  addGeometry(g, g.color.a < 1.0f ? out.transparent : out.opaque);
}

}  // namespace

Eigen::Matrix<float, 3, 4> unitMeshMatrix(const Eigen::Matrix3d& R_WL,
                                          const Eigen::Vector3d& scale,
                                          const Eigen::Vector3d& p_WL) {
  Eigen::Matrix<float, 3, 4> M;
  M.leftCols<3>() = (R_WL * scale.asDiagonal()).cast<float>();
  M.col(3) = p_WL.cast<float>();
  return M;
}

void buildDrawList(const Scene& scene, DrawList& out) {
  out.opaque.clear();
  out.walls.clear();
  out.ground.clear();
  out.xray.clear();
  out.transparent.clear();
  out.labels.clear();
  const SceneStyle& style = scene.style;

  for (const SceneGeometry& g : scene.bodies) addGeometryByAlpha(g, out);
  for (const SceneGeometry& g : scene.walls) addGeometry(g, out.walls);
  if (scene.ground) {
    addGeometry(*scene.ground, out.ground);
    for (DrawInstance& instance : out.ground) {
      instance.casts_shadow = false;
      instance.specular = 0.08f;
    }
  }

  for (const SceneCandidate& c : scene.candidates) {
    addSphere(c.p_W, style.candidate_radius, opaque(candidateColor(style, c.state)), 0.35f, true,
              out.opaque);
  }

  // pushes end at the body they push; contact forces start where they act
  for (const SceneArrow& arrow : scene.push_arrows) {
    const Eigen::Vector3d tail = arrow.p_W - style.push_arrow_scale * arrow.f_W;
    addArrow(tail, arrow.p_W, style.arrow_radius, opaque(style.push_arrow), out.xray);
    if (!arrow.label.empty()) {
      out.labels.push_back(DrawLabel{tail, arrow.label, opaque(style.push_arrow)});
    }
  }
  for (const SceneArrow& arrow : scene.contact_arrows) {
    const Eigen::Vector3d tip = arrow.p_W + style.contact_arrow_scale * arrow.f_W;
    addArrow(arrow.p_W, tip, 0.6 * style.arrow_radius, opaque(style.contact_arrow), out.xray);
    if (!arrow.label.empty()) {
      out.labels.push_back(DrawLabel{tip, arrow.label, opaque(style.contact_arrow)});
    }
  }

  const double r = style.marker_radius;
  const double gz = scene.ground_z;
  if (scene.p_WZmp) addDisc(*scene.p_WZmp, gz, 1.3 * r, 0.002, opaque(style.zmp), out.xray);
  for (const Eigen::Vector3d& cop : scene.p_WCop) {
    addDisc(cop, gz, 0.9 * r, 0.003, opaque(style.cop), out.xray);
  }
  if (scene.p_WCom) {
    const Eigen::Vector3d& com = *scene.p_WCom;
    addSphere(com, r, opaque(style.com), 0.3f, true, out.xray);
    addSegment(com, Eigen::Vector3d(com.x(), com.y(), gz), 0.12 * r, opaque(style.com), 0.3f,
               false, out.xray);
    addDisc(com, gz, 0.6 * r, 0.004, opaque(style.com), out.xray);
  }

  // ground polylines are lifted by their own radius so they are not half buried
  const double line_radius = 0.5 * style.line_width;
  auto on_ground = [&](const std::vector<Eigen::Vector3d>& points,
                       std::vector<Eigen::Vector3d>& lifted) {
    lifted.clear();
    for (const Eigen::Vector3d& p : points) {
      lifted.emplace_back(p.x(), p.y(), gz + kLineLift + line_radius);
    }
  };
  std::vector<Eigen::Vector3d>& lifted = out.scratch_points;
  on_ground(scene.support_polygon_W, lifted);
  addPolyline(lifted, true, line_radius, opaque(style.support_polygon), out.xray);
  on_ground(scene.zmp_preview_W, lifted);
  addPolyline(lifted, false, line_radius, opaque(style.zmp_preview), out.xray);
  addPolyline(scene.com_preview_W, false, line_radius, opaque(style.com_preview), out.xray);
  on_ground(scene.zmp_trail_W, lifted);
  addPolyline(lifted, false, 0.7 * line_radius, opaque(style.zmp_trail), out.xray);
  for (const auto& [a, b] : scene.slack_W) {
    const double z = gz + kLineLift + line_radius;
    addSegment(Eigen::Vector3d(a.x(), a.y(), z), Eigen::Vector3d(b.x(), b.y(), z), 1.5 * line_radius,
               opaque(style.slack), 0.5f, false, out.xray);
  }
  if (scene.p_WComRef) {
    // smaller than the CoM's own marker, in the preview's colour
    const Eigen::Vector3d& c = *scene.p_WComRef;
    addSphere(c, 0.45 * r, opaque(style.com_preview), 0.6f, true, out.xray);
    addDisc(c, gz, 0.45 * r, 0.004, opaque(style.com_preview), out.xray);
  }

  for (const SceneFootstep& step : scene.footsteps) {
    const Rgba color = step.is_left ? style.left_footstep : style.right_footstep;
    const Eigen::Matrix3d R = step.X_WF.linear();
    const Eigen::Vector3d p = step.X_WF.translation();
    DrawInstance fill = makeInstance(
        PrimitiveMesh::Box,
        unitMeshMatrix(R, Eigen::Vector3d(step.length, step.width, 0.002),
                       p + R.col(2) * 0.001),
        color, false);
    fill.emissive = 0.3f;
    (color.a < 1.0f ? out.transparent : out.opaque).push_back(fill);
    // the outline keeps the footstep readable where the fill is faint
    const Eigen::Vector3d hx = 0.5 * step.length * R.col(0);
    const Eigen::Vector3d hy = 0.5 * step.width * R.col(1);
    const Eigen::Vector3d lift = (0.002 + line_radius) * R.col(2);
    const Eigen::Vector3d corners[4] = {p + hx + hy + lift, p - hx + hy + lift,
                                        p - hx - hy + lift, p + hx - hy + lift};
    const Rgba outline = step.current ? style.current_footstep : opaque(color);
    const double thickness = (step.current ? 1.2 : 0.6) * line_radius;
    for (int i = 0; i < 4; ++i) {
      addSegment(corners[i], corners[(i + 1) % 4], thickness, outline, 0.3f, false, out.xray);
    }
  }
}

}  // namespace pushsim::engine
