#include "app/gui/picking.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace pushsim::app {
namespace {

// the smallest root t >= 0 of a t^2 + 2 b t + c = 0, if any
std::optional<double> firstRoot(double a, double b, double c) {
  if (a <= 0.0) return std::nullopt;
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  const double t0 = (-b - s) / a;
  const double t1 = (-b + s) / a;
  if (t0 >= 0.0) return t0;
  if (t1 >= 0.0) return t1;
  return std::nullopt;
}

}  // namespace

Ray mouseRay(const engine::Camera& camera, int width, int height, double x, double y) {
  const Eigen::Vector3d f = (camera.p_WTarget - camera.p_WEye).normalized();
  Eigen::Vector3d s = f.cross(camera.up_W);
  if (s.squaredNorm() < 1e-12) s = f.unitOrthogonal();
  s.normalize();
  const Eigen::Vector3d u = s.cross(f);
  // the pinhole of projectionMatrix: ndc y = tan-scaled height, x also scaled by the aspect
  const double t = std::tan(0.5 * camera.fovy_deg * std::numbers::pi / 180.0);
  const double aspect = static_cast<double>(width) / height;
  const double ndc_x = 2.0 * x / width - 1.0;
  const double ndc_y = 1.0 - 2.0 * y / height;
  const Eigen::Vector3d d = (f + s * (ndc_x * t * aspect) + u * (ndc_y * t)).normalized();
  return Ray(camera.p_WEye, d);
}

std::optional<double> rayBox(const Ray& ray, const Eigen::Isometry3d& X_WG,
                             const Eigen::Vector3d& size) {
  const Eigen::Isometry3d X_GW = X_WG.inverse();
  const Eigen::Vector3d o = X_GW * ray.origin();
  const Eigen::Vector3d d = X_GW.linear() * ray.direction();
  const Eigen::Vector3d h = 0.5 * size;
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = std::numeric_limits<double>::infinity();
  // slabs: the ray is inside the box where it is inside all three
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (std::abs(o[k]) > h[k]) return std::nullopt;
      continue;
    }
    double a = (-h[k] - o[k]) / d[k];
    double b = (h[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t_in = std::max(t_in, a);
    t_out = std::min(t_out, b);
  }
  if (t_in > t_out || t_out < 0.0) return std::nullopt;
  return t_in >= 0.0 ? t_in : t_out;
}

std::optional<double> raySphere(const Ray& ray, const Eigen::Vector3d& p_WCenter, double radius) {
  const Eigen::Vector3d m = ray.origin() - p_WCenter;
  return firstRoot(ray.direction().squaredNorm(), m.dot(ray.direction()),
                   m.squaredNorm() - radius * radius);
}

std::optional<double> rayCylinder(const Ray& ray, const Eigen::Isometry3d& X_WG, double radius,
                                  double length) {
  const Eigen::Isometry3d X_GW = X_WG.inverse();
  const Eigen::Vector3d o = X_GW * ray.origin();
  const Eigen::Vector3d d = X_GW.linear() * ray.direction();
  const double h = 0.5 * length;
  std::optional<double> best;
  auto consider = [&](double t) {
    if (t >= 0.0 && (!best || t < *best)) best = t;
  };
  // the side: the infinite cylinder x^2 + y^2 = r^2, within the caps
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0.0) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - radius * radius;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double s = std::sqrt(disc);
      for (const double t : {(-b - s) / a, (-b + s) / a}) {
        if (std::abs(o.z() + t * d.z()) <= h) consider(t);
      }
    }
  }
  // the caps z = +-h, within the radius
  if (std::abs(d.z()) > 1e-15) {
    for (const double z : {-h, h}) {
      const double t = (z - o.z()) / d.z();
      const Eigen::Vector3d p = o + t * d;
      if (p.x() * p.x() + p.y() * p.y() <= radius * radius) consider(t);
    }
  }
  return best;
}

std::optional<PickHit> pickBody(const control::Model& model,
                                const std::vector<Eigen::Isometry3d>& X_WB, const Ray& ray) {
  std::optional<PickHit> best;
  for (std::size_t i = 0; i < model.collisions.size(); ++i) {
    const control::Geometry& g = model.collisions[i];
    const Eigen::Isometry3d X_WG = X_WB.at(g.body) * g.X_BG;
    std::optional<double> t;
    switch (g.shape.type) {
      case control::Shape::Type::Box: t = rayBox(ray, X_WG, g.shape.size); break;
      case control::Shape::Type::Sphere: t = raySphere(ray, X_WG.translation(), g.shape.size.x()); break;
      case control::Shape::Type::Cylinder:
        t = rayCylinder(ray, X_WG, g.shape.size.x(), g.shape.size.y());
        break;
      case control::Shape::Type::Mesh: break;
    }
    if (!t || (best && *t >= best->distance)) continue;
    PickHit hit;
    hit.geometry = static_cast<int>(i);
    hit.link = g.link;
    hit.distance = *t;
    hit.p_W = ray.pointAt(*t);
    const int frame = model.findFrame(g.link);
    const Eigen::Isometry3d X_WL =
        frame >= 0 ? X_WB.at(model.frames[frame].body) * model.frames[frame].X_BF : X_WB.at(g.body);
    hit.p_L = X_WL.inverse() * hit.p_W;
    best = hit;
  }
  return best;
}

}  // namespace pushsim::app
