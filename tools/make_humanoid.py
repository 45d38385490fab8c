#!/usr/bin/env python3
"""Generate the pushsim humanoid: URDF, OBJ visual meshes, named postures and their doc.

The robot is modelled on the 31-DoF simulated Sarcos hydraulic humanoid of S. Mason's
2018 thesis (7 joints per leg, 3 in the torso, 7 per arm, floating base), with the
thesis' mass (62.5 kg) and standing CoM height (0.78 m).

Everything under assets/humanoid/ and docs/humanoid.md is written by this script; edit
the parameters here and regenerate, never the outputs.

    python3 tools/make_humanoid.py            # write the files, verify, print a summary
    python3 tools/make_humanoid.py --check    # regenerate in memory, fail if files differ

The postures are not typed in: they are solved by forward kinematics on the URDF as it
was written (parsed back from the XML text), so the numbers in postures.yaml are
consistent with the file to the printed precision. Any violated design constraint raises
an AssertionError (non-zero exit), so a bad edit cannot produce files silently.

Pure Python 3 standard library.
"""

import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

# ---------------------------------------------------------------------------------------
# design parameters [m, kg, rad]; x forward, y left, z up, pelvis frame at q = 0
# ---------------------------------------------------------------------------------------

TOTAL_MASS = 62.5          # thesis ch. 5 robot mass [kg]
COM_HEIGHT = 0.78          # thesis ch. 5 CoM height [m]

HIP_Y = 0.10               # lateral hip offset from the pelvis origin = half stance width
HIP_Z = -0.05              # hip joint centres below the pelvis origin
THIGH = 0.35               # hip centre -> knee axis
SHANK = 0.35               # knee axis -> ankle axis intersection
ANKLE_H = 0.08             # ankle axis intersection above the sole plane
FOOT_L = 0.22              # sole length
FOOT_W = 0.10              # sole width
HEEL = 0.07                # ankle -> heel edge, so the sole spans x in [-HEEL, FOOT_L - HEEL]
SOLE_T = 0.03              # thickness of the foot collision box
TORSO_Z = 0.10             # waist (torso joints) above the pelvis origin
SHOULDER_Y = 0.20          # shoulder centre lateral offset, chest frame
SHOULDER_Z = 0.30          # shoulder centre above the waist
NECK_Z = 0.31              # head attachment above the waist
UPPER_ARM = 0.28           # shoulder centre -> elbow axis
FOREARM = 0.25             # elbow axis -> wrist axis intersection
HAND = (0.08, 0.035, 0.10)  # hand box: depth x, thickness y, length z
HAND_Z = -0.065            # hand box centre below the wrist

STANCE_HALF = HIP_Y        # sole frames at y = +-STANCE_HALF in the stand posture
SWING_LIFT = 0.07          # swing sole height in the one-foot postures
CENTRE_X = FOOT_L / 2.0 - HEEL  # sole centre ahead of the ankle [m]: the stand_centered CoM x
ARM_ABD = 0.15             # shoulder abduction in every posture (arms clear of the body)
ELBOW_STAND = -0.30        # slight elbow flexion (flexion is negative about +y)

# masses [kg]; their sum is asserted to be TOTAL_MASS exactly
MASS = {
    "pelvis": 8.0,
    "hip_1": 0.7, "hip_2": 0.7, "thigh": 6.8, "shank": 3.5,
    "ankle_1": 0.3, "ankle_2": 0.3, "foot": 1.2,
    "torso_1": 0.5, "torso_2": 0.5, "chest": 13.9, "head": 3.0,
    "shoulder_1": 0.4, "shoulder_2": 0.4, "upper_arm": 1.9, "forearm": 1.2,
    "wrist_1": 0.2, "wrist_2": 0.2, "hand": 0.5,
}

# colours (rgba) of the research-humanoid look: light shell, dark joints
MATERIALS = [
    ("shell", (0.90, 0.91, 0.93, 1.0)),
    ("joint", (0.22, 0.24, 0.27, 1.0)),
    ("accent", (0.10, 0.45, 0.85, 1.0)),
    ("visor", (0.05, 0.06, 0.09, 1.0)),
    ("rubber", (0.12, 0.12, 0.13, 1.0)),
]

HALF_PI = math.pi / 2.0
MIN_PRINCIPAL_INERTIA = 1e-4  # [kg m^2]
LIMIT_MARGIN = 0.02           # every posture stays this far inside the limits [rad]
CLEARANCE = 0.01              # minimum clearance between non-adjacent parts [m]

# ---------------------------------------------------------------------------------------
# small linear algebra on tuples/lists (3-vectors, 3x3 row-major matrices)
# ---------------------------------------------------------------------------------------


def v_add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def v_sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def v_scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def v_dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def v_cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def v_norm(a):
    return math.sqrt(v_dot(a, a))


def m_mul(A, B):
    return tuple(tuple(sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3))
                 for i in range(3))


def m_vec(A, v):
    return tuple(A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2] for i in range(3))


def m_t(A):
    return tuple(tuple(A[j][i] for j in range(3)) for i in range(3))


IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return ((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c))


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return ((c, 0.0, s), (0.0, 1.0, 0.0), (-s, 0.0, c))


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return ((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0))


def rot_axis(axis, t):
    """Rodrigues rotation about a unit axis."""
    x, y, z = axis
    c, s, C = math.cos(t), math.sin(t), 1.0 - math.cos(t)
    return ((c + x * x * C, x * y * C - z * s, x * z * C + y * s),
            (y * x * C + z * s, c + y * y * C, y * z * C - x * s),
            (z * x * C - y * s, z * y * C + x * s, c + z * z * C))


def rpy_to_r(rpy):
    """URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return m_mul(rot_z(rpy[2]), m_mul(rot_y(rpy[1]), rot_x(rpy[0])))


def zyx_from_r(R):
    """(a, b, c) with R = Rz(a) Ry(b) Rx(c); asserts no gimbal lock."""
    sb = max(-1.0, min(1.0, -R[2][0]))
    assert abs(sb) < 0.99, "ZYX decomposition near gimbal lock"
    return (math.atan2(R[1][0], R[0][0]), math.asin(sb), math.atan2(R[2][1], R[2][2]))


def rpy_from_r(R):
    a, b, c = zyx_from_r(R)
    return (c, b, a)


def m_dist(A, B):
    return max(abs(A[i][j] - B[i][j]) for i in range(3) for j in range(3))


def solve_linear(A, b):
    """Gaussian elimination with partial pivoting; A is n x n (list of lists)."""
    n = len(b)
    M = [list(A[i]) + [b[i]] for i in range(n)]
    for col in range(n):
        piv = max(range(col, n), key=lambda r: abs(M[r][col]))
        assert abs(M[piv][col]) > 1e-14, "singular Jacobian"
        M[col], M[piv] = M[piv], M[col]
        for r in range(col + 1, n):
            f = M[r][col] / M[col][col]
            for k in range(col, n + 1):
                M[r][k] -= f * M[col][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (M[r][n] - sum(M[r][k] * x[k] for k in range(r + 1, n))) / M[r][r]
    return x


def newton(residual, x0, tol, step=1e-7, max_iter=60, max_step=0.05, what="system"):
    """Newton's method with a central-difference Jacobian; raises if it does not converge."""
    x = list(x0)
    for _ in range(max_iter):
        r = residual(x)
        if max(abs(v) for v in r) < tol:
            return x
        n = len(x)
        J = [[0.0] * n for _ in r]
        for j in range(n):
            xp, xm = list(x), list(x)
            xp[j] += step
            xm[j] -= step
            rp, rm = residual(xp), residual(xm)
            for i in range(len(r)):
                J[i][j] = (rp[i] - rm[i]) / (2.0 * step)
        dx = solve_linear(J, [-v for v in r])
        # damp long steps so an iterate never leaves the reachable workspace
        scale = min(1.0, max_step / max(abs(d) for d in dx))
        x = [xi + scale * di for xi, di in zip(x, dx)]
    raise AssertionError("Newton did not converge for %s (residual %s)" % (what, r))


def quat_from_r(R):
    """Unit quaternion [w, x, y, z] with w >= 0."""
    tr = R[0][0] + R[1][1] + R[2][2]
    w = math.sqrt(max(0.0, 1.0 + tr)) / 2.0
    x = math.copysign(math.sqrt(max(0.0, 1.0 + R[0][0] - R[1][1] - R[2][2])) / 2.0,
                      R[2][1] - R[1][2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - R[0][0] + R[1][1] - R[2][2])) / 2.0,
                      R[0][2] - R[2][0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - R[0][0] - R[1][1] + R[2][2])) / 2.0,
                      R[1][0] - R[0][1])
    return (w, x, y, z)


# ---------------------------------------------------------------------------------------
# inertia of uniform solids about their centre, principal axes along the link frame
# ---------------------------------------------------------------------------------------


def box_inertia(m, dx, dy, dz):
    return (m * (dy * dy + dz * dz) / 12.0, m * (dx * dx + dz * dz) / 12.0,
            m * (dx * dx + dy * dy) / 12.0)


def cylinder_inertia(m, r, length):  # axis z
    i = m * (3.0 * r * r + length * length) / 12.0
    return (i, i, m * r * r / 2.0)


def ellipsoid_inertia(m, a, b, c):  # semi-axes
    return (m * (b * b + c * c) / 5.0, m * (a * a + c * c) / 5.0, m * (a * a + b * b) / 5.0)


# ---------------------------------------------------------------------------------------
# triangle meshes for the visuals
# ---------------------------------------------------------------------------------------


class Mesh:
    """Indexed triangle mesh, counter-clockwise faces seen from outside."""

    def __init__(self, name, vertices, faces):
        self.name = name
        self.vertices = vertices
        self.faces = faces

    def mapped(self, fn):
        return Mesh(self.name, [fn(*v) for v in self.vertices], list(self.faces))

    def signed_volume(self):
        vol = 0.0
        for a, b, c in self.faces:
            vol += v_dot(self.vertices[a], v_cross(self.vertices[b], self.vertices[c])) / 6.0
        return vol

    def check_closed(self):
        """Every directed edge once, and its reverse once: closed, consistently oriented."""
        edges = set()
        for a, b, c in self.faces:
            for e in ((a, b), (b, c), (c, a)):
                assert e not in edges, "%s: edge %s used twice" % (self.name, e)
                edges.add(e)
        for a, b in edges:
            assert (b, a) in edges, "%s: open edge %s" % (self.name, (a, b))
        assert self.signed_volume() > 0.0, "%s: faces point inwards" % self.name

    def normals(self):
        """Area-weighted vertex normals."""
        acc = [(0.0, 0.0, 0.0)] * len(self.vertices)
        for a, b, c in self.faces:
            va, vb, vc = self.vertices[a], self.vertices[b], self.vertices[c]
            n = v_cross(v_sub(vb, va), v_sub(vc, va))
            for i in (a, b, c):
                acc[i] = v_add(acc[i], n)
        out = []
        for n in acc:
            length = v_norm(n)
            assert length > 0.0, "%s: vertex without area" % self.name
            out.append(v_scale(n, 1.0 / length))
        return out

    def bounds(self):
        return (tuple(min(v[i] for v in self.vertices) for i in range(3)),
                tuple(max(v[i] for v in self.vertices) for i in range(3)))

    def to_obj(self):
        self.check_closed()
        lines = ["# %s: generated by tools/make_humanoid.py, do not edit" % self.name,
                 "# units: metres, in the frame of the link that references it",
                 "o %s" % self.name]
        for v in self.vertices:
            lines.append("v %s %s %s" % tuple(fmt(x, 5) for x in v))
        for n in self.normals():
            lines.append("vn %s %s %s" % tuple(fmt(x, 4) for x in n))
        for a, b, c in self.faces:
            lines.append("f %d//%d %d//%d %d//%d" % (a + 1, a + 1, b + 1, b + 1, c + 1, c + 1))
        return "\n".join(lines) + "\n"


def spow(c, e):
    return math.copysign(abs(c) ** e, c)


def superellipsoid(name, e1, e2, rings=20, segments=32):
    """Unit superellipsoid |x|^(2/e2)+... ; e1 shapes the z profile, e2 the cross-section.

    e = 1 gives an ellipsoid; e -> 0 a box. Poles are single vertices.
    """
    verts = [(0.0, 0.0, -1.0)]
    for i in range(1, rings):
        eta = -HALF_PI + math.pi * i / rings
        ce, se = math.cos(eta), math.sin(eta)
        for j in range(segments):
            w = -math.pi + 2.0 * math.pi * j / segments
            verts.append((spow(ce, e1) * spow(math.cos(w), e2),
                          spow(ce, e1) * spow(math.sin(w), e2), spow(se, e1)))
    verts.append((0.0, 0.0, 1.0))
    top = len(verts) - 1

    def ring(i, j):
        return 1 + i * segments + (j % segments)

    faces = []
    for j in range(segments):
        faces.append((0, ring(0, j + 1), ring(0, j)))
        faces.append((top, ring(rings - 2, j), ring(rings - 2, j + 1)))
    for i in range(rings - 2):
        for j in range(segments):
            a, b = ring(i, j), ring(i, j + 1)
            c, d = ring(i + 1, j + 1), ring(i + 1, j)
            faces.append((a, b, c))
            faces.append((a, c, d))
    mesh = Mesh(name, verts, faces)
    if mesh.signed_volume() < 0.0:
        mesh.faces = [(a, c, b) for a, b, c in faces]
    return mesh


def smoothstep(a, b, t):
    u = max(0.0, min(1.0, (t - a) / (b - a)))
    return u * u * (3.0 - 2.0 * u)


def rounded_box(name, centre, half, e=0.3):
    return superellipsoid(name, e, e).mapped(
        lambda x, y, z: (centre[0] + half[0] * x, centre[1] + half[1] * y,
                         centre[2] + half[2] * z))


def limb(name, z_top, z_bot, r_top, r_bot, bulge=0.0, depth=1.0):
    """Tapered, slightly elliptical rounded cylinder between z_top and z_bot (z_top > z_bot).

    `bulge` adds a muscle-like swelling in the upper half; `depth` scales x vs y.
    """
    zc, hz = (z_top + z_bot) / 2.0, (z_top - z_bot) / 2.0

    def f(x, y, z):
        t = (1.0 - z) / 2.0  # 0 at the top, 1 at the bottom
        r = r_top + (r_bot - r_top) * t + bulge * math.sin(math.pi * min(1.0, 1.4 * t))
        return (depth * r * x, r * y, zc + hz * z)

    return superellipsoid(name, 0.35, 1.0, rings=24, segments=32).mapped(f)


def housing(name, radius, length):
    """Joint actuator housing: rounded cylinder along z, centred at the origin."""
    return superellipsoid(name, 0.25, 1.0, rings=12, segments=24).mapped(
        lambda x, y, z: (radius * x, radius * y, 0.5 * length * z))


def foot_shell():
    """Shoe-like shell over the sole plate: flat bottom, high heel, low toe."""
    x0, x1 = -HEEL + 0.004, FOOT_L - HEEL - 0.004
    bottom = -ANKLE_H + 0.010  # top of the 1 cm rubber sole plate

    def f(x, y, z):
        t = (x + 1.0) / 2.0  # 0 at the heel, 1 at the toe
        height = 0.030 + 0.045 * (1.0 - smoothstep(0.30, 0.95, t))
        width = 0.5 * FOOT_W - 0.003
        return (x0 + (x1 - x0) * t, width * y, bottom + height * (z + 1.0) / 2.0)

    return superellipsoid("foot", 0.30, 0.35, rings=20, segments=36).mapped(f)


def chest_shell():
    """Chest in the chest frame (waist origin): constant depth so the push point is on it."""
    z0, z1 = 0.035, SHOULDER_Z + 0.045

    def f(x, y, z):
        t = (z + 1.0) / 2.0  # 0 at the waist, 1 at the shoulders
        half_w = 0.115 + 0.040 * smoothstep(0.0, 0.8, t)
        return (0.100 * x, half_w * y, z0 + (z1 - z0) * t)

    return superellipsoid("chest", 0.40, 0.40, rings=24, segments=36).mapped(f)


def head_shell():
    return superellipsoid("head", 1.0, 1.0).mapped(
        lambda x, y, z: (0.010 + 0.095 * x, 0.085 * y, 0.135 + 0.115 * z))


def visor_shell():
    """Dark face plate: a thick patch of the head ellipsoid's surface, slightly proud of it."""
    centre, semi = (0.010, 0.0, 0.135), (0.095, 0.085, 0.115)
    n_az, n_el = 24, 8
    az0, az1 = math.radians(-62.0), math.radians(62.0)
    el0, el1 = math.radians(-4.0), math.radians(26.0)

    def point(i, j, scale):
        az = az0 + (az1 - az0) * i / n_az
        el = el0 + (el1 - el0) * j / n_el
        # round the plate's corners by pulling the top and bottom rows in at the sides
        squeeze = 1.0 - 0.35 * (abs(2.0 * i / n_az - 1.0) ** 4) * abs(2.0 * j / n_el - 1.0)
        el = (el0 + el1) / 2.0 + (el - (el0 + el1) / 2.0) * squeeze
        d = (semi[0] * math.cos(el) * math.cos(az), semi[1] * math.cos(el) * math.sin(az),
             semi[2] * math.sin(el))
        return v_add(centre, v_scale(d, scale))

    verts, faces = [], []
    for scale in (1.035, 0.99):  # outer, inner surface
        for i in range(n_az + 1):
            for j in range(n_el + 1):
                verts.append(point(i, j, scale))
    inner = (n_az + 1) * (n_el + 1)

    def idx(i, j, layer):
        return layer * inner + i * (n_el + 1) + j

    for i in range(n_az):
        for j in range(n_el):
            a, b, c, d = idx(i, j, 0), idx(i + 1, j, 0), idx(i + 1, j + 1, 0), idx(i, j + 1, 0)
            faces += [(a, b, c), (a, c, d)]
            a, b, c, d = idx(i, j, 1), idx(i + 1, j, 1), idx(i + 1, j + 1, 1), idx(i, j + 1, 1)
            faces += [(a, c, b), (a, d, c)]
    # side walls along the boundary loop of the grid
    loop = ([(i, 0) for i in range(n_az)] + [(n_az, j) for j in range(n_el)]
            + [(i, n_el) for i in range(n_az, 0, -1)] + [(0, j) for j in range(n_el, 0, -1)])
    for k, (i, j) in enumerate(loop):
        i2, j2 = loop[(k + 1) % len(loop)]
        a, b = idx(i, j, 0), idx(i2, j2, 0)
        c, d = idx(i2, j2, 1), idx(i, j, 1)
        faces += [(a, d, c), (a, c, b)]
    mesh = Mesh("visor", verts, faces)
    if mesh.signed_volume() < 0.0:
        mesh.faces = [(a, c, b) for a, b, c in faces]
    return mesh


def make_meshes():
    meshes = [
        rounded_box("pelvis", (0.0, 0.0, 0.01), (0.085, 0.125, 0.070), 0.35),
        limb("thigh", 0.005, -THIGH + 0.045, 0.072, 0.052, bulge=0.010, depth=1.08),
        limb("shank", -0.035, -SHANK + 0.040, 0.052, 0.036, bulge=0.010, depth=1.05),
        foot_shell(),
        chest_shell(),
        head_shell(),
        visor_shell(),
        limb("upper_arm", -0.030, -UPPER_ARM + 0.035, 0.046, 0.038),
        limb("forearm", -0.035, -FOREARM + 0.030, 0.040, 0.030),
        rounded_box("hand", (0.0, 0.0, HAND_Z),
                    (HAND[0] / 2.0, HAND[1] / 2.0, HAND[2] / 2.0), 0.3),
        housing("hip_housing", 0.060, 0.110),
        housing("knee_housing", 0.055, 0.115),
        housing("ankle_housing", 0.040, 0.090),
        housing("waist_housing", 0.060, 0.170),
        housing("shoulder_housing", 0.052, 0.085),
        housing("elbow_housing", 0.042, 0.085),
        housing("wrist_housing", 0.028, 0.055),
    ]
    return {m.name: m for m in meshes}


# ---------------------------------------------------------------------------------------
# the robot description as plain data
# ---------------------------------------------------------------------------------------

ROT_Y_AXIS_TO_Z = (HALF_PI, 0.0, 0.0)   # rpy that lays a z-aligned housing along y
ROT_X_AXIS_TO_Z = (0.0, HALF_PI, 0.0)   # ... along x


class Link:
    def __init__(self, name, mass=None, com=(0.0, 0.0, 0.0), inertia=None, note=""):
        self.name = name
        self.mass = mass
        self.com = com
        self.inertia = inertia
        self.visuals = []     # (geometry, xyz, rpy, material)
        self.collisions = []  # (geometry, xyz, rpy)
        self.note = note      # dimensions for the doc table

    def visual(self, geom, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0), material="shell"):
        self.visuals.append((geom, xyz, rpy, material))
        return self

    def collision(self, geom, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)):
        self.collisions.append((geom, xyz, rpy))
        return self


class Joint:
    def __init__(self, name, jtype, parent, child, xyz, axis=None, limits=None,
                 rpy=(0.0, 0.0, 0.0)):
        self.name = name
        self.type = jtype
        self.parent = parent
        self.child = child
        self.xyz = xyz
        self.rpy = rpy
        self.axis = axis
        self.limits = limits  # (lower, upper, velocity, effort)


AX = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def side_limits(lo, hi, s, axis):
    """Left-side limits (lo, hi); the right side mirrors joints about x and z."""
    if s < 0 and axis in ("x", "z"):
        return (-hi, -lo)
    return (lo, hi)


def small_link(name, mass, edge):
    return Link(name, mass, (0.0, 0.0, 0.0), box_inertia(mass, edge, edge, edge),
                "intermediate link; inertia of a solid %g m cube" % edge)


def mesh(name):
    return ("mesh", "meshes/%s.obj" % name)


def build_robot():
    links, joints = [], []

    def add(parent, joint_name, axis, xyz, link, lim):
        lo, hi, vel, eff = lim
        joints.append(Joint(joint_name, "revolute", parent, link.name, xyz, AX[axis],
                            (lo, hi, vel, eff)))
        links.append(link)

    def fixed(parent, joint_name, link, xyz, rpy=(0.0, 0.0, 0.0)):
        joints.append(Joint(joint_name, "fixed", parent, link.name, xyz, rpy=rpy))
        links.append(link)

    m = MASS["pelvis"]
    pelvis = Link("pelvis", m, (0.0, 0.0, 0.01), box_inertia(m, 0.18, 0.26, 0.15),
                  "inertia of a solid box 0.18 x 0.26 x 0.15 m")
    pelvis.visual(mesh("pelvis"))
    pelvis.collision(("box", (0.17, 0.25, 0.14)), (0.0, 0.0, 0.01))
    links.append(pelvis)
    fixed("pelvis", "imu_joint", Link("imu", note="IMU on the pelvis"), (0.0, 0.0, 0.03))

    # legs: left first, then right (the depth-first joint order the code relies on)
    for s, p in ((1.0, "l_"), (-1.0, "r_")):
        def L(lo, hi, axis):
            return side_limits(lo, hi, s, axis)

        m = MASS["hip_1"]
        hip1 = small_link(p + "hip_1", m, 0.10)
        hip1.visual(mesh("hip_housing"), rpy=ROT_Y_AXIS_TO_Z, material="joint")
        add("pelvis", p + "hip_fe", "y", (0.0, s * HIP_Y, HIP_Z), hip1,
            L(-2.0, 0.5, "y") + (6.0, 250.0))
        add(p + "hip_1", p + "hip_aa", "x", (0.0, 0.0, 0.0), small_link(p + "hip_2",
            MASS["hip_2"], 0.10), L(-0.5, 0.8, "x") + (6.0, 250.0))
        m = MASS["thigh"]
        thigh = Link(p + "thigh", m, (0.0, 0.0, -0.15), cylinder_inertia(m, 0.065, THIGH - 0.02),
                     "length %.3f m (hip -> knee); inertia of a solid cylinder r 0.065" % THIGH)
        thigh.visual(mesh("thigh"))
        thigh.collision(("cylinder", 0.062, THIGH - 0.02), (0.0, 0.0, -(THIGH + 0.02) / 2.0))
        add(p + "hip_2", p + "hip_rot", "z", (0.0, 0.0, 0.0), thigh,
            L(-0.6, 0.8, "z") + (6.0, 200.0))
        m = MASS["shank"]
        shank = Link(p + "shank", m, (0.0, 0.0, -0.14), cylinder_inertia(m, 0.05, SHANK - 0.03),
                     "length %.3f m (knee -> ankle); inertia of a solid cylinder r 0.05" % SHANK)
        shank.visual(mesh("knee_housing"), rpy=ROT_Y_AXIS_TO_Z, material="joint")
        shank.visual(mesh("shank"))
        # ends 5 cm above the ankle so that a tilting foot never puts the shank on the ground
        shank.collision(("cylinder", 0.048, SHANK - 0.05), (0.0, 0.0, -(SHANK - 0.05) / 2.0))
        add(p + "thigh", p + "knee", "y", (0.0, 0.0, -THIGH), shank, (0.0, 2.3, 8.0, 250.0))
        add(p + "shank", p + "ankle_rot", "z", (0.0, 0.0, -SHANK),
            small_link(p + "ankle_1", MASS["ankle_1"], 0.07), L(-0.5, 0.5, "z") + (8.0, 100.0))
        ankle2 = small_link(p + "ankle_2", MASS["ankle_2"], 0.07)
        ankle2.visual(mesh("ankle_housing"), rpy=ROT_Y_AXIS_TO_Z, material="joint")
        add(p + "ankle_1", p + "ankle_fe", "y", (0.0, 0.0, 0.0), ankle2,
            (-0.7, 0.8, 8.0, 150.0))
        m = MASS["foot"]
        foot = Link(p + "foot", m, (0.035, 0.0, -0.05), box_inertia(m, 0.20, 0.09, 0.06),
                    "sole %.2f x %.2f m, ankle %.2f m from the heel, %.2f m above the sole"
                    % (FOOT_L, FOOT_W, HEEL, ANKLE_H))
        sole_centre = (FOOT_L / 2.0 - HEEL, 0.0)
        foot.visual(mesh("foot"))
        foot.visual(("box", (FOOT_L, FOOT_W, 0.01)),
                    (sole_centre[0], 0.0, -ANKLE_H + 0.005), material="rubber")
        foot.collision(("box", (FOOT_L, FOOT_W, SOLE_T)),
                       (sole_centre[0], 0.0, -ANKLE_H + SOLE_T / 2.0))
        add(p + "ankle_2", p + "ankle_aa", "x", (0.0, 0.0, 0.0), foot,
            L(-0.5, 0.35, "x") + (8.0, 150.0))
        fixed(p + "foot", p + "sole_joint",
              Link(p + "sole", note="sole plane, directly below the ankle axes"),
              (0.0, 0.0, -ANKLE_H))

    # torso
    torso1 = small_link("torso_1", MASS["torso_1"], 0.10)
    torso1.visual(mesh("waist_housing"), rpy=ROT_Y_AXIS_TO_Z, material="joint")
    add("pelvis", "torso_fe", "y", (0.0, 0.0, TORSO_Z), torso1, (-0.4, 0.9, 4.0, 150.0))
    add("torso_1", "torso_aa", "x", (0.0, 0.0, 0.0), small_link("torso_2", MASS["torso_2"], 0.10),
        (-0.4, 0.4, 4.0, 150.0))
    m = MASS["chest"]
    chest = Link("chest", m, (-0.01, 0.0, 0.17), box_inertia(m, 0.20, 0.28, 0.30),
                 "box 0.20 x 0.28 x 0.30 m above the waist; shoulders %.2f m above it"
                 % SHOULDER_Z)
    chest.visual(mesh("chest"))
    chest.visual(("box", (0.004, 0.10, 0.022)), (0.099, 0.0, 0.25), material="accent")
    chest.collision(("box", (0.20, 0.28, 0.30)), (0.0, 0.0, 0.18))
    add("torso_2", "torso_rot", "z", (0.0, 0.0, 0.0), chest, (-0.8, 0.8, 4.0, 100.0))

    # arms (left, then the neck, then right: file order = depth-first order)
    for s, p in ((1.0, "l_"), (-1.0, "r_")):
        def L(lo, hi, axis):
            return side_limits(lo, hi, s, axis)

        sh1 = small_link(p + "shoulder_1", MASS["shoulder_1"], 0.08)
        sh1.visual(mesh("shoulder_housing"), rpy=ROT_Y_AXIS_TO_Z, material="joint")
        add("chest", p + "shoulder_fe", "y", (0.0, s * SHOULDER_Y, SHOULDER_Z), sh1,
            (-3.0, 0.8, 6.0, 100.0))
        add(p + "shoulder_1", p + "shoulder_aa", "x", (0.0, 0.0, 0.0),
            small_link(p + "shoulder_2", MASS["shoulder_2"], 0.08),
            L(-0.1, 2.8, "x") + (6.0, 100.0))
        m = MASS["upper_arm"]
        upper = Link(p + "upper_arm", m, (0.0, 0.0, -0.12),
                     cylinder_inertia(m, 0.045, UPPER_ARM - 0.02),
                     "length %.3f m (shoulder -> elbow); inertia of a solid cylinder r 0.045"
                     % UPPER_ARM)
        upper.visual(mesh("upper_arm"))
        upper.collision(("cylinder", 0.044, UPPER_ARM - 0.03),
                        (0.0, 0.0, -(UPPER_ARM + 0.03) / 2.0))
        add(p + "shoulder_2", p + "shoulder_rot", "z", (0.0, 0.0, 0.0), upper,
            (-1.4, 1.4, 6.0, 100.0))
        m = MASS["forearm"]
        fore = Link(p + "forearm", m, (0.0, 0.0, -0.11),
                    cylinder_inertia(m, 0.038, FOREARM - 0.02),
                    "length %.3f m (elbow -> wrist); inertia of a solid cylinder r 0.038"
                    % FOREARM)
        fore.visual(mesh("elbow_housing"), rpy=ROT_Y_AXIS_TO_Z, material="joint")
        fore.visual(mesh("forearm"))
        fore.collision(("cylinder", 0.037, FOREARM - 0.02), (0.0, 0.0, -(FOREARM - 0.02) / 2.0))
        add(p + "upper_arm", p + "elbow", "y", (0.0, 0.0, -UPPER_ARM), fore,
            (-2.4, 0.0, 8.0, 80.0))
        add(p + "forearm", p + "wrist_rot", "z", (0.0, 0.0, -FOREARM),
            small_link(p + "wrist_1", MASS["wrist_1"], 0.06), (-1.5, 1.5, 10.0, 20.0))
        w2 = small_link(p + "wrist_2", MASS["wrist_2"], 0.06)
        w2.visual(mesh("wrist_housing"), rpy=ROT_Y_AXIS_TO_Z, material="joint")
        add(p + "wrist_1", p + "wrist_fe", "y", (0.0, 0.0, 0.0), w2, (-1.2, 1.2, 10.0, 20.0))
        m = MASS["hand"]
        hand = Link(p + "hand", m, (0.0, 0.0, -0.06), box_inertia(m, *HAND),
                    "box %.3f x %.3f x %.3f m" % HAND)
        hand.visual(mesh("hand"), material="joint")
        hand.collision(("box", HAND), (0.0, 0.0, HAND_Z))
        add(p + "wrist_2", p + "wrist_aa", "x", (0.0, 0.0, 0.0), hand,
            L(-0.5, 0.5, "x") + (10.0, 20.0))
        # palm normal (frame z) points laterally outward: +y on the left, -y on the right
        fixed(p + "hand", p + "palm_joint",
              Link(p + "palm", note="palm contact centre, z = outward palm normal"),
              (0.0, s * HAND[1] / 2.0, HAND_Z), (-s * HALF_PI, 0.0, 0.0))
        if s > 0:
            m = MASS["head"]
            head = Link("head", m, (0.01, 0.0, 0.135), ellipsoid_inertia(m, 0.095, 0.085, 0.115),
                        "ellipsoid 0.19 x 0.17 x 0.23 m")
            head.visual(("cylinder", 0.035, 0.05), (0.0, 0.0, 0.025), material="joint")
            head.visual(mesh("head"))
            head.visual(mesh("visor"), material="visor")
            head.collision(("sphere", 0.11), (0.01, 0.0, 0.135))
            fixed("chest", "neck", head, (0.0, 0.0, NECK_Z))

    fixed("chest", "torso_push_joint",
          Link("torso_push", note="front chest surface, push point (normal +x)"),
          (0.10, 0.0, 0.20))
    return links, joints


# ---------------------------------------------------------------------------------------
# URDF text
# ---------------------------------------------------------------------------------------


def fmt(x, digits=6):
    s = "%.*f" % (digits, x)
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    if s in ("-0", ""):
        s = "0"
    return s


def fvec(v, digits=6):
    return " ".join(fmt(x, digits) for x in v)


def geometry_xml(g):
    if g[0] == "box":
        return '<box size="%s"/>' % fvec(g[1])
    if g[0] == "cylinder":
        return '<cylinder radius="%s" length="%s"/>' % (fmt(g[1]), fmt(g[2]))
    if g[0] == "sphere":
        return '<sphere radius="%s"/>' % fmt(g[1])
    return '<mesh filename="%s"/>' % g[1]


def urdf_text(links, joints):
    out = ['<?xml version="1.0"?>',
           "<!-- pushsim humanoid: GENERATED by tools/make_humanoid.py, do not edit by hand.",
           "     31 revolute joints on a floating base (root link pelvis), modelled on the",
           "     simulated Sarcos humanoid of Mason 2018. Units: m, kg, kg m^2, rad, N m, rad/s.",
           "     Frames: x forward, y left, z up; every revolute joint frame is aligned with the",
           "     pelvis frame at q = 0. Mesh paths are relative to this file. -->",
           '<robot name="pushsim_humanoid">']
    for name, rgba in MATERIALS:
        out.append('  <material name="%s"><color rgba="%s"/></material>' % (name, fvec(rgba, 3)))
    by_name = {l.name: l for l in links}
    emitted = set()

    def emit_link(l):
        if l.mass is None:
            out.append('  <link name="%s"/>' % l.name)
            return
        out.append('  <link name="%s">' % l.name)
        ixx, iyy, izz = l.inertia
        out.append("    <inertial>")
        out.append('      <origin xyz="%s" rpy="0 0 0"/>' % fvec(l.com))
        out.append('      <mass value="%s"/>' % fmt(l.mass))
        out.append('      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>'
                   % (fmt(ixx, 8), fmt(iyy, 8), fmt(izz, 8)))
        out.append("    </inertial>")
        for g, xyz, rpy, mat in l.visuals:
            out.append("    <visual>")
            out.append('      <origin xyz="%s" rpy="%s"/>' % (fvec(xyz), fvec(rpy, 9)))
            out.append("      <geometry>%s</geometry>" % geometry_xml(g))
            out.append('      <material name="%s"/>' % mat)
            out.append("    </visual>")
        for g, xyz, rpy in l.collisions:
            out.append("    <collision>")
            out.append('      <origin xyz="%s" rpy="%s"/>' % (fvec(xyz), fvec(rpy, 9)))
            out.append("      <geometry>%s</geometry>" % geometry_xml(g))
            out.append("    </collision>")
        out.append("  </link>")

    emit_link(by_name["pelvis"])
    emitted.add("pelvis")
    for j in joints:
        child = by_name[j.child]
        emit_link(child)
        emitted.add(child.name)
        out.append('  <joint name="%s" type="%s">' % (j.name, j.type))
        out.append('    <parent link="%s"/>' % j.parent)
        out.append('    <child link="%s"/>' % j.child)
        out.append('    <origin xyz="%s" rpy="%s"/>' % (fvec(j.xyz), fvec(j.rpy, 9)))
        if j.type == "revolute":
            lo, hi, vel, eff = j.limits
            out.append('    <axis xyz="%s"/>' % fvec(j.axis))
            out.append('    <limit lower="%s" upper="%s" velocity="%s" effort="%s"/>'
                       % (fmt(lo), fmt(hi), fmt(vel), fmt(eff)))
        out.append("  </joint>")
    assert emitted == set(by_name), "links without a joint: %s" % (set(by_name) - emitted)
    out.append("</robot>")
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------------------------------
# the model parsed back from the URDF text: kinematics and mass properties
# ---------------------------------------------------------------------------------------


def floats(text):
    return tuple(float(x) for x in text.split())


class Model:
    """What the C++ side will see: parsed from the XML, not from the Python objects."""

    def __init__(self, text):
        root = ET.fromstring(text)
        assert root.tag == "robot"
        self.links = {}
        self.link_order = []
        for el in root.findall("link"):
            name = el.get("name")
            assert name not in self.links, "duplicate link " + name
            inert = el.find("inertial")
            info = {"el": el, "mass": 0.0, "com": (0.0, 0.0, 0.0), "I": None}
            if inert is not None:
                origin = inert.find("origin")
                info["com"] = floats(origin.get("xyz"))
                assert floats(origin.get("rpy")) == (0.0, 0.0, 0.0)
                info["mass"] = float(inert.find("mass").get("value"))
                i = inert.find("inertia")
                info["I"] = ((float(i.get("ixx")), float(i.get("ixy")), float(i.get("ixz"))),
                             (float(i.get("ixy")), float(i.get("iyy")), float(i.get("iyz"))),
                             (float(i.get("ixz")), float(i.get("iyz")), float(i.get("izz"))))
            self.links[name] = info
            self.link_order.append(name)
        self.joints = []
        self.children = {n: [] for n in self.links}
        self.parent_joint = {}
        for el in root.findall("joint"):
            origin = el.find("origin")
            j = {"name": el.get("name"), "type": el.get("type"),
                 "parent": el.find("parent").get("link"), "child": el.find("child").get("link"),
                 "xyz": floats(origin.get("xyz")), "rpy": floats(origin.get("rpy"))}
            if j["type"] == "revolute":
                j["axis"] = floats(el.find("axis").get("xyz"))
                lim = el.find("limit")
                j["lower"], j["upper"] = float(lim.get("lower")), float(lim.get("upper"))
                j["velocity"], j["effort"] = float(lim.get("velocity")), float(lim.get("effort"))
            assert j["parent"] in self.links and j["child"] in self.links, j["name"]
            assert j["child"] not in self.parent_joint, "two parents for " + j["child"]
            j["R"] = rpy_to_r(j["rpy"])
            self.joints.append(j)
            self.children[j["parent"]].append(j)
            self.parent_joint[j["child"]] = j
        roots = [n for n in self.links if n not in self.parent_joint]
        assert roots == ["pelvis"], "root must be pelvis, got %s" % roots
        self.root = "pelvis"
        self.revolute = self.dfs_revolute(lambda js: js)
        self.total_mass = sum(l["mass"] for l in self.links.values())

    def dfs_revolute(self, order):
        names = []

        def visit(link):
            for j in order(self.children[link]):
                if j["type"] == "revolute":
                    names.append(j["name"])
                visit(j["child"])

        visit(self.root)
        return names

    def joint(self, name):
        for j in self.joints:
            if j["name"] == name:
                return j
        raise KeyError(name)

    def fk(self, base_p, base_R, q):
        """World pose (R, p) of every link; q maps revolute joint name -> angle [rad]."""
        X = {self.root: (base_R, base_p)}

        def visit(link):
            R, p = X[link]
            for j in self.children[link]:
                Rc = m_mul(R, j["R"])
                if j["type"] == "revolute":
                    Rc = m_mul(Rc, rot_axis(j["axis"], q[j["name"]]))
                X[j["child"]] = (Rc, v_add(p, m_vec(R, j["xyz"])))
                visit(j["child"])

        visit(self.root)
        return X

    def com(self, X):
        acc = (0.0, 0.0, 0.0)
        for name, info in self.links.items():
            if info["mass"] > 0.0:
                R, p = X[name]
                acc = v_add(acc, v_scale(v_add(p, m_vec(R, info["com"])), info["mass"]))
        return v_scale(acc, 1.0 / self.total_mass)


# ---------------------------------------------------------------------------------------
# postures: inverse kinematics of the legs and a Newton solve for the base
# ---------------------------------------------------------------------------------------


def leg_ik(model, base_p, base_R, q, p, sole_p, sole_R=IDENTITY):
    """Set side p's leg joints so its sole frame is at (sole_p, sole_R); hip_rot stays 0.

    Position of the ankle centre from (hip_fe, hip_aa, knee); the three ankle joints then
    give the orientation exactly (ankle_rot, ankle_fe, ankle_aa are a ZYX Euler triple).
    """
    sole = model.joint(p + "sole_joint")
    ankle_target = v_sub(sole_p, m_vec(sole_R, sole["xyz"]))
    q[p + "hip_rot"] = 0.0
    for n in ("ankle_rot", "ankle_fe", "ankle_aa"):
        q[p + n] = 0.0
    names = [p + "hip_fe", p + "hip_aa", p + "knee"]
    X = model.fk(base_p, base_R, q)
    reach = v_norm(v_sub(ankle_target, X[p + "hip_1"][1]))
    straight = v_norm(model.joint(p + "knee")["xyz"]) + v_norm(model.joint(p + "ankle_rot")["xyz"])
    assert reach < straight - 1e-3, \
        "%sleg IK: ankle target %.4f m from the hip, beyond the %.3f m leg" % (p, reach, straight)

    def residual(x):
        for n, v in zip(names, x):
            q[n] = v
        X = model.fk(base_p, base_R, q)
        return list(v_sub(X[p + "ankle_1"][1], ankle_target))

    # warm start from the current angles, but never from the straight-knee singularity
    x0 = [q[names[0]], q[names[1]], q[names[2]]]
    if abs(x0[2]) < 0.05:
        x0 = [-0.2, x0[1], 0.4]
    x = newton(residual, x0, tol=1e-13, what=p + "leg IK")
    for n, v in zip(names, x):
        q[n] = v
    X = model.fk(base_p, base_R, q)
    R_shank = X[p + "shank"][0]
    a, b, c = zyx_from_r(m_mul(m_t(R_shank), sole_R))
    q[p + "ankle_rot"], q[p + "ankle_fe"], q[p + "ankle_aa"] = a, b, c
    return q


def upper_body(q):
    for n in ("torso_fe", "torso_aa", "torso_rot"):
        q[n] = 0.0
    for s, p in ((1.0, "l_"), (-1.0, "r_")):
        q[p + "shoulder_fe"] = 0.0
        q[p + "shoulder_aa"] = s * ARM_ABD
        q[p + "shoulder_rot"] = 0.0
        q[p + "elbow"] = ELBOW_STAND
        for n in ("wrist_rot", "wrist_fe", "wrist_aa"):
            q[p + n] = 0.0
    return q


def solve_stand(model, com_x=0.0):
    """Both soles flat at (0, +-STANCE_HALF, 0); CoM at COM_HEIGHT, com_x [m] ahead of the ankles.

    com_x = 0 is `stand` (CoM over the ankles); com_x = CENTRE_X is `stand_centered` (CoM over
    the centre of the support polygon).
    """
    soles = {"l_": (0.0, STANCE_HALF, 0.0), "r_": (0.0, -STANCE_HALF, 0.0)}
    q = upper_body({n: 0.0 for n in model.revolute})

    def pose(x):
        base_p = (x[0], 0.0, x[1])
        for p, target in soles.items():
            leg_ik(model, base_p, IDENTITY, q, p, target)
        return base_p

    def residual(x):
        c = model.com(model.fk(pose(x), IDENTITY, q))
        return [c[0] - com_x, c[2] - COM_HEIGHT]

    # start with the knees bent about 0.4 rad (cos 0.2 = 0.98)
    hip = model.joint("l_hip_fe")["xyz"]
    leg = -sum(model.joint("l_" + n)["xyz"][2] for n in ("knee", "ankle_rot", "sole_joint"))
    x = newton(residual, [com_x, 0.98 * leg - hip[2]], tol=1e-12, step=1e-6,
               what="stand" if com_x == 0.0 else "stand com_x %.3f" % com_x)
    return pose(x), IDENTITY, dict(q), ["l_sole", "r_sole"]


def solve_one_foot(model, stand_base, stand_q, support, swing):
    """Stand on `support` (sole where it was in stand), lift `swing` by SWING_LIFT.

    Unknowns: base position. Equations: CoM over the support ankle (x, y) and the support
    knee bent as in stand. The pelvis and torso stay upright.
    """
    sy = STANCE_HALF if support == "l_" else -STANCE_HALF
    support_sole = (0.0, sy, 0.0)
    swing_sole = (0.0, -sy, SWING_LIFT)
    q = dict(stand_q)

    def pose(x):
        base_p = tuple(x)
        leg_ik(model, base_p, IDENTITY, q, support, support_sole)
        leg_ik(model, base_p, IDENTITY, q, swing, swing_sole)
        return base_p

    def residual(x):
        c = model.com(model.fk(pose(x), IDENTITY, q))
        return [c[0] - support_sole[0], c[1] - support_sole[1],
                q[support + "knee"] - stand_q[support + "knee"]]

    x0 = [stand_base[0], 1.2 * sy, stand_base[2]]
    x = newton(residual, x0, tol=1e-12, step=1e-6, what="one foot " + support)
    return pose(x), IDENTITY, dict(q), [support + "sole"]


def rounded_posture(model, posture, digits=10):
    base_p, base_R, q, support = posture
    return (tuple(round(v, digits) for v in base_p), base_R,
            {n: round(q[n], digits) for n in model.revolute}, support)


# ---------------------------------------------------------------------------------------
# verification
# ---------------------------------------------------------------------------------------


def check_model(model):
    assert len(model.revolute) == 31, "expected 31 revolute joints, got %d" % len(model.revolute)
    # the lead's parser walks children in file order, urdfdom alone in name order: agree
    by_name = model.dfs_revolute(lambda js: sorted(js, key=lambda j: j["name"]))
    assert by_name == model.revolute, "file order and name order give different DFS orders"
    expected = []
    for p in ("l_", "r_"):
        expected += [p + n for n in ("hip_fe", "hip_aa", "hip_rot", "knee", "ankle_rot",
                                     "ankle_fe", "ankle_aa")]
    expected += ["torso_fe", "torso_aa", "torso_rot"]
    for p in ("l_", "r_"):
        expected += [p + n for n in ("shoulder_fe", "shoulder_aa", "shoulder_rot", "elbow",
                                     "wrist_rot", "wrist_fe", "wrist_aa")]
    assert model.revolute == expected, model.revolute
    axes = {"fe": "y", "aa": "x", "rot": "z", "knee": "y", "elbow": "y"}
    for j in model.joints:
        if j["type"] == "revolute":
            assert j["rpy"] == (0.0, 0.0, 0.0), j["name"] + " origin rpy must be zero"
            key = j["name"].split("_")[-1]
            assert j["axis"] == AX[axes[key]], "%s axis %s" % (j["name"], j["axis"])
            assert j["lower"] < j["upper"] and j["velocity"] > 0 and j["effort"] > 0
        elif j["child"] in ("l_palm", "r_palm"):
            pass  # rotated so that z is the palm normal
        else:
            assert j["rpy"] == (0.0, 0.0, 0.0), j["name"]
    assert abs(model.total_mass - TOTAL_MASS) < 1e-9, "total mass %.12f" % model.total_mass
    for name, info in model.links.items():
        if info["I"] is None:
            assert name in ("imu", "l_sole", "r_sole", "l_palm", "r_palm", "torso_push"), name
            continue
        I = info["I"]
        d = (I[0][0], I[1][1], I[2][2])
        assert I[0][1] == I[0][2] == I[1][2] == 0.0
        assert min(d) >= MIN_PRINCIPAL_INERTIA, "%s principal inertia %s" % (name, d)
        assert d[0] + d[1] >= d[2] and d[1] + d[2] >= d[0] and d[0] + d[2] >= d[1], name
        base = name[2:] if name[:2] in ("l_", "r_") else name
        if base in ("hip_1", "hip_2", "ankle_1", "ankle_2", "shoulder_1", "shoulder_2",
                    "wrist_1", "wrist_2", "torso_1", "torso_2"):
            assert 0.2 <= info["mass"] <= 1.0, name
    # sole below the ankle axes, foot box exactly the sole
    for p in ("l_", "r_"):
        for n in ("ankle_fe", "ankle_aa"):
            assert model.joint(p + n)["xyz"] == (0.0, 0.0, 0.0), "ankle axes must intersect"
        sole = model.joint(p + "sole_joint")
        assert sole["parent"] == p + "foot" and sole["xyz"][:2] == (0.0, 0.0)
        foot_el = model.links[p + "foot"]["el"]
        cols = foot_el.findall("collision")
        assert len(cols) == 1
        box = cols[0].find("geometry/box")
        size = floats(box.get("size"))
        xyz = floats(cols[0].find("origin").get("xyz"))
        assert size[:2] == (FOOT_L, FOOT_W), size
        assert abs(xyz[2] - size[2] / 2.0 - sole["xyz"][2]) < 1e-12, "box bottom off the sole"
        assert abs((xyz[0] - size[0] / 2.0) - (-HEEL)) < 1e-12, "heel edge"
        assert abs((xyz[0] + size[0] / 2.0) - (FOOT_L - HEEL)) < 1e-12, "toe edge"
    # collision primitives only, visual meshes exist
    for name, info in model.links.items():
        for c in info["el"].findall("collision"):
            assert c.find("geometry")[0].tag in ("box", "cylinder", "sphere"), name
        for v in info["el"].findall("visual"):
            g = v.find("geometry")[0]
            if g.tag == "mesh":
                f = g.get("filename")
                assert f.startswith("meshes/") and "://" not in f, f


def capsules(model, X):
    """Conservative capsules (segment + radius) around each limb collision cylinder."""
    caps = {}
    for name, info in model.links.items():
        for c in info["el"].findall("collision"):
            g = c.find("geometry")[0]
            xyz = floats(c.find("origin").get("xyz"))
            R, p = X[name]
            if g.tag == "cylinder":
                r, length = float(g.get("radius")), float(g.get("length"))
                a = v_add(xyz, (0.0, 0.0, length / 2.0))
                b = v_sub(xyz, (0.0, 0.0, length / 2.0))
                caps[name] = (v_add(p, m_vec(R, a)), v_add(p, m_vec(R, b)), r)
            elif g.tag == "box" and name.endswith("hand"):
                sx, sy, sz = floats(g.get("size"))
                r = math.hypot(sx, sy) / 2.0
                a = v_add(xyz, (0.0, 0.0, sz / 2.0 - r))
                b = v_sub(xyz, (0.0, 0.0, sz / 2.0 - r))
                caps[name] = (v_add(p, m_vec(R, a)), v_add(p, m_vec(R, b)), r)
    return caps


def boxes(model, X, names):
    out = {}
    for name in names:
        c = model.links[name]["el"].find("collision")
        size = floats(c.find("geometry/box").get("size"))
        xyz = floats(c.find("origin").get("xyz"))
        R, p = X[name]
        out[name] = (R, v_add(p, m_vec(R, xyz)), v_scale(size, 0.5))
    return out


def point_box_distance(pt, box):
    R, c, h = box
    local = m_vec(m_t(R), v_sub(pt, c))
    d = tuple(max(abs(local[i]) - h[i], 0.0) for i in range(3))
    return v_norm(d)


def segment_distance(a0, a1, b0, b1, samples=40):
    best = float("inf")
    for i in range(samples + 1):
        pa = v_add(a0, v_scale(v_sub(a1, a0), i / samples))
        for k in range(samples + 1):
            pb = v_add(b0, v_scale(v_sub(b1, b0), k / samples))
            best = min(best, v_norm(v_sub(pa, pb)))
    return best


def clearances(model, X):
    """Smallest gaps [m] between the arms and the trunk/legs, and between the legs."""
    caps = capsules(model, X)
    bx = boxes(model, X, ["pelvis", "chest"])
    gaps = {}
    for p in ("l_", "r_"):
        for limb_name in (p + "upper_arm", p + "forearm", p + "hand"):
            a, b, r = caps[limb_name]
            for box_name, box in bx.items():
                d = min(point_box_distance(v_add(a, v_scale(v_sub(b, a), i / 40.0)), box)
                        for i in range(41)) - r
                gaps[(limb_name, box_name)] = d
            for leg in ("l_thigh", "r_thigh", "l_shank", "r_shank"):
                c0, c1, rc = caps[leg]
                gaps[(limb_name, leg)] = segment_distance(a, b, c0, c1) - r - rc
    for a_name, b_name in (("l_thigh", "r_thigh"), ("l_shank", "r_shank")):
        a0, a1, ra = caps[a_name]
        b0, b1, rb = caps[b_name]
        gaps[(a_name, b_name)] = segment_distance(a0, a1, b0, b1) - ra - rb
    return gaps


def foot_box_min_z(model, X, p):
    R, c, h = boxes(model, X, [p + "foot"])[p + "foot"]
    zs = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                zs.append(v_add(c, m_vec(R, (sx * h[0], sy * h[1], sz * h[2])))[2])
    return min(zs)


def evaluate(model, name, posture):
    base_p, base_R, q, support = posture
    X = model.fk(base_p, base_R, q)
    com = model.com(X)
    info = {"com": com, "X": X, "support": support}
    for p in ("l_", "r_"):
        R, pos = X[p + "sole"]
        info[p + "sole"] = (pos, R)
        info[p + "ankle"] = X[p + "ankle_1"][1]
        R, pos = X[p + "palm"]
        info[p + "palm"] = (pos, m_vec(R, (0.0, 0.0, 1.0)))
    info["torso_push"] = X["torso_push"][1]
    info["gaps"] = clearances(model, X)
    # checks common to all postures
    for j in model.joints:
        if j["type"] == "revolute":
            v = q[j["name"]]
            assert j["lower"] + LIMIT_MARGIN < v < j["upper"] - LIMIT_MARGIN, \
                "%s: %s = %.4f outside (%.3f, %.3f)" % (name, j["name"], v, j["lower"],
                                                         j["upper"])
    assert m_dist(X["chest"][0], IDENTITY) < 1e-12, name + ": torso not upright"
    assert m_dist(X["pelvis"][0], IDENTITY) < 1e-12, name + ": pelvis not upright"
    for s in support:
        pos, R = info[s]
        assert abs(pos[2]) < 1e-6, "%s: %s not on the ground: z = %g" % (name, s, pos[2])
        assert m_dist(R, IDENTITY) < 1e-6, "%s: %s not flat" % (name, s)
        p = s[:2]
        assert abs(foot_box_min_z(model, X, p)) < 1e-6, name + ": foot box not on the ground"
    for (a, b), d in info["gaps"].items():
        assert d > CLEARANCE, "%s: %s and %s only %.4f m apart" % (name, a, b, d)
    return info


def check_postures(model, postures, infos):
    st = infos["stand"]
    c = st["com"]
    assert abs(c[2] - COM_HEIGHT) < 1e-6, "stand CoM height %.6f" % c[2]
    la, ra = st["l_ankle"], st["r_ankle"]
    assert abs(c[0] - la[0]) < 0.01 and abs(c[0] - ra[0]) < 0.01, "CoM not over the ankles"
    assert abs(c[1] - (la[1] + ra[1]) / 2.0) < 1e-9, "CoM not midway between the feet"
    width = st["l_sole"][0][1] - st["r_sole"][0][1]
    assert 0.18 <= width <= 0.22, "stance width %.3f" % width
    knee = postures["stand"][2]["l_knee"]
    assert 0.3 <= knee <= 0.5, "stand knee %.3f rad outside [0.3, 0.5]" % knee
    for p in ("l_", "r_"):
        n = st[p + "palm"][1]
        s = 1.0 if p == "l_" else -1.0
        assert s * n[1] > 0.95, "%s palm normal %s is not lateral" % (p, n)
    for name, sup, sw in (("one_foot_left", "l_", "r_"), ("one_foot_right", "r_", "l_")):
        info = infos[name]
        c = info["com"]
        a = info[sup + "ankle"]
        assert abs(c[0] - a[0]) < 1e-6 and abs(c[1] - a[1]) < 1e-6, name + ": CoM off ankle"
        lift = info[sw + "sole"][0][2]
        assert 0.05 <= lift <= 0.10, "%s: swing lift %.3f" % (name, lift)
        assert foot_box_min_z(model, info["X"], sw) > 0.05, name + ": swing foot too low"
        assert v_norm(v_sub(info[sup + "sole"][0], st[sup + "sole"][0])) < 1e-6, \
            name + ": support sole moved from stand"
    # stand_centered: the soles of stand, the CoM over the sole centres at the stand height
    sc = infos["stand_centered"]
    c = sc["com"]
    assert abs(c[2] - COM_HEIGHT) < 1e-6, "stand_centered CoM height %.6f" % c[2]
    for p in ("l_", "r_"):
        assert v_norm(v_sub(sc[p + "sole"][0], st[p + "sole"][0])) < 1e-6, \
            "stand_centered: %ssole moved from stand" % p
        assert abs(c[0] - (sc[p + "sole"][0][0] + CENTRE_X)) < 1e-6, \
            "stand_centered: CoM not over the sole centre"
    assert abs(c[1] - (sc["l_ankle"][1] + sc["r_ankle"][1]) / 2.0) < 1e-9, \
        "stand_centered: CoM not midway between the feet"
    # the two one-foot postures mirror each other
    L, R = postures["one_foot_left"], postures["one_foot_right"]
    assert abs(L[0][1] + R[0][1]) < 1e-8 and abs(L[0][2] - R[0][2]) < 1e-8
    for n, v in L[2].items():
        other = ("r_" + n[2:]) if n.startswith("l_") else ("l_" + n[2:]) if n.startswith("r_") \
            else n
        sign = -1.0 if n.split("_")[-1] in ("aa", "rot") else 1.0
        assert abs(R[2][other] - sign * v) < 1e-7, "one-foot postures not mirrored at " + n


# ---------------------------------------------------------------------------------------
# postures.yaml and docs/humanoid.md
# ---------------------------------------------------------------------------------------

POSTURE_NOTES = {
    "stand": "double support, knees bent, torso upright, CoM over the ankles",
    "one_foot_left": "standing on the LEFT foot, right foot lifted, CoM over the left ankle",
    "one_foot_right": "standing on the RIGHT foot, left foot lifted, CoM over the right ankle",
    "stand_centered": "double support, soles as in stand, CoM over the centre of the support "
                      "polygon (%.2f m ahead of the ankles)" % CENTRE_X,
}


def yaml_text(model, postures, infos):
    out = ["# pushsim humanoid named postures: GENERATED by tools/make_humanoid.py, do not edit.",
           "# Robot: humanoid.urdf beside this file. World frame: z up, x forward, y left;",
           "# the ground is the plane z = 0. Units: m and rad.",
           "#   base_position    pelvis origin in world [m]",
           "#   base_orientation pelvis orientation, unit quaternion in the order [w, x, y, z]",
           "#   support          feet on the ground: left, right",
           "#   joints           angle [rad] of every one of the 31 revolute joints, listed in",
           "#                    the URDF's depth-first order",
           "# Supporting soles are flat on z = 0 to 1e-9 m (forward kinematics of the URDF).",
           "postures:"]
    for name, posture in postures.items():
        base_p, base_R, q, support = posture
        info = infos[name]
        c = info["com"]
        out.append("  %s:" % name)
        out.append("    # %s" % POSTURE_NOTES[name])
        out.append("    # CoM in world [m]: [%s]; CoM height %.6f m" % (fvec3(c), c[2]))
        for p in ("l_", "r_"):
            pos, R = info[p + "sole"]
            out.append("    # %ssole in world [m]: [%s], rpy [%s]" % (p, fvec3(pos),
                                                                      fvec3(rpy_from_r(R))))
        for p in ("l_", "r_"):
            out.append("    # %sankle centre in world [m]: [%s]" % (p, fvec3(info[p + "ankle"])))
        for p in ("l_", "r_"):
            pos, n = info[p + "palm"]
            out.append("    # %spalm in world [m]: [%s], normal [%s]" % (p, fvec3(pos), fvec3(n)))
        sides = [{"l_sole": "left", "r_sole": "right"}[f] for f in support]
        out.append("    support: [%s]  # feet on the ground" % ", ".join(sides))
        out.append("    base_position: [%s]" % ", ".join(yfloat(v) for v in base_p))
        out.append("    base_orientation: [%s]  # [w, x, y, z]"
                   % ", ".join(yfloat(v) for v in quat_from_r(base_R)))
        out.append("    joints:")
        for n in model.revolute:
            out.append("      %s: %s" % (n, yfloat(q[n])))
    return "\n".join(out) + "\n"


def yfloat(v):
    s = "%.10f" % v
    s = s.rstrip("0")
    if s.endswith("."):
        s += "0"
    return "0.0" if s in ("-0.0",) else s


def clean(x):
    """No "-0.000000" in printed tables."""
    return 0.0 if abs(x) < 5e-7 else x


def fvec3(v):
    return ", ".join("%.6f" % clean(x) for x in v)


def doc_text(model, links, postures, infos, meshes):
    st = infos["stand"]
    c = st["com"]
    out = []
    w = out.append
    w("# The pushsim humanoid")
    w("")
    w("`assets/humanoid/humanoid.urdf` is a 31-DoF torque-controlled humanoid on a floating "
      "base, modelled on the simulated Sarcos hydraulic humanoid of Mason (2018): 7 joints per "
      "leg, 3 in the torso, 7 per arm, total mass %.1f kg and a standing CoM height of %.2f m "
      "(the values of the thesis' chapter 5 experiments). Its standing height is about %.2f m."
      % (model.total_mass, COM_HEIGHT, head_top(model, st["X"])))
    w("")
    w("This page, the URDF, the meshes and `assets/humanoid/postures.yaml` are all generated by "
      "`tools/make_humanoid.py` (Python 3 standard library only). Do not edit them by hand: "
      "change the parameters at the top of the script and regenerate:")
    w("")
    w("```sh")
    w("python3 tools/make_humanoid.py           # rewrite the files, verify, print a summary")
    w("python3 tools/make_humanoid.py --check   # exit 1 if the committed files are stale")
    w("```")
    w("")
    w("The script parses the URDF back from the XML it wrote and solves the postures with its "
      "own forward kinematics, so the posture numbers are those of the file. It asserts, and "
      "fails loudly otherwise: 31 revolute joints in the order below, unit x/y/z axes with "
      "zero-rpy joint origins, total mass %.1f kg, physical inertias (positive, triangle "
      "inequality, principal moments >= %g kg m^2), the foot box exactly on the sole plane, "
      "stand CoM height %.2f m over the ankles, supporting soles flat on z = 0 to 1e-6 m, "
      "every posture at least %.2f rad inside the joint limits, and at least %.0f mm between "
      "the arms and the trunk/legs and between the legs (conservative capsules)."
      % (TOTAL_MASS, MIN_PRINCIPAL_INERTIA, COM_HEIGHT, LIMIT_MARGIN, CLEARANCE * 1000))
    w("")
    w("## Conventions")
    w("")
    w("- Frames: x forward, y left, z up. Every revolute joint frame is aligned with the "
      "pelvis frame at q = 0 (zero-rpy origins), and every axis is +x, +y or +z.")
    w("- Joint order (depth-first, children in file order, which here equals name order): "
      "left leg, right leg, torso, left arm, right arm.")
    w("- Signs follow the right-hand rule about the +axis, so for the pitch (y) joints a "
      "positive angle swings a hanging limb backwards: `hip_fe` < 0 is hip flexion (thigh "
      "forward), `knee` > 0 is knee flexion, `ankle_fe` > 0 is plantar flexion (toes down), "
      "`elbow` < 0 is elbow flexion, `shoulder_fe` < 0 raises the arm forwards, `torso_fe` > 0 "
      "leans the chest forwards. For roll (x) joints a positive angle moves a hanging limb "
      "towards +y: abduction on the left side, adduction on the right; the limits are mirrored.")
    w("- Fixed frames are massless links (no `<inertial>`): `l_sole`/`r_sole` (sole plane "
      "directly below the ankle axes' intersection, z up, x forward), `l_palm`/`r_palm`, "
      "`torso_push` and `imu`. The head is fixed to the chest by the `neck` joint and has mass.")
    w("- The sole spans x in [%.2f, +%.2f] m and y in [%.2f, +%.2f] m of the sole frame (so the "
      "capture-point bounds are %.2f m to the toe and %.2f m to the heel). The foot collision "
      "box is exactly %.2f x %.2f x %.2f m with its bottom face in the sole plane."
      % (-HEEL, FOOT_L - HEEL, -FOOT_W / 2, FOOT_W / 2, FOOT_L - HEEL, HEEL,
         FOOT_L, FOOT_W, SOLE_T))
    w("- Collision geometry is primitives only: boxes (pelvis, chest, feet, hands), cylinders "
      "(limbs), a sphere (head). The intermediate links have none. Self-collision is meant "
      "to be off in the simulator; the geometry is kept clear anyway.")
    w("- Visuals are OBJ meshes (`meshes/*.obj`, paths relative to the URDF, no scale, "
      "vertex normals included, closed and outward-oriented) plus a few primitives, coloured "
      "by the materials %s." % ", ".join("`%s` %s" % (n, fvec(c_[:3], 2)) for n, c_ in MATERIALS))
    w("")
    w("## Links")
    w("")
    w("| link | mass [kg] | CoM in link [m] | principal inertia about CoM [kg m^2] | notes |")
    w("|---|---:|---|---|---|")
    for l in links:
        if l.mass is None:
            continue
        w("| `%s` | %s | (%s) | %s | %s |"
          % (l.name, fmt(l.mass), fvec(l.com, 3).replace(" ", ", "),
             ", ".join("%.2e" % v for v in l.inertia), l.note))
    w("| **total** | **%s** | | | |" % fmt(model.total_mass))
    w("")
    w("Key dimensions: hip centres %.2f m apart and %.2f m below the pelvis origin, thigh "
      "%.2f m, shank %.2f m, ankle %.2f m above the sole, waist (torso joints) %.2f m above "
      "the pelvis origin, shoulders %.2f m above the waist and %.2f m apart, upper arm %.2f m, "
      "forearm %.2f m, head attached %.2f m above the waist."
      % (2 * HIP_Y, -HIP_Z, THIGH, SHANK, ANKLE_H, TORSO_Z, SHOULDER_Z, 2 * SHOULDER_Y,
         UPPER_ARM, FOREARM, NECK_Z))
    w("")
    legs = sum(l.mass for l in links if l.name[:2] in ("l_", "r_") and any(
        k in l.name for k in ("hip", "thigh", "shank", "ankle", "foot")))
    w("Why these proportions: the CoM height is fixed at %.2f m by the thesis, and the knees "
      "should be bent moderately (0.3-0.5 rad) when standing. With the heavy hydraulic legs "
      "(%.1f kg of the %.1f kg are in the legs) the CoM sits only a little above the hip "
      "joints, so 0.35 m thigh and shank give a %.2f rad stand knee; 0.38 m segments would "
      "need about 0.9 rad of knee bend (or even heavier legs) to bring the CoM down to %.2f m."
      % (COM_HEIGHT, legs, model.total_mass, postures["stand"][2]["l_knee"], COM_HEIGHT))
    w("")
    w("## Joints")
    w("")
    w("| # | joint | parent -> child | axis | origin in parent [m] | lower [rad] | upper [rad] "
      "| velocity [rad/s] | effort [N m] |")
    w("|---:|---|---|---|---|---:|---:|---:|---:|")
    idx = 0
    for j in model.joints:
        if j["type"] != "revolute":
            continue
        axis = "xyz"[j["axis"].index(1.0)]
        w("| %d | `%s` | %s -> %s | %s | (%s) | %.2f | %.2f | %g | %g |"
          % (idx, j["name"], j["parent"], j["child"], axis, fvec(j["xyz"], 3).replace(" ", ", "),
             j["lower"], j["upper"], j["velocity"], j["effort"]))
        idx += 1
    w("")
    w("## Frames (fixed joints)")
    w("")
    w("| frame | joint | parent | origin in parent [m] | rpy [rad] | meaning |")
    w("|---|---|---|---|---|---|")
    notes = {l.name: l.note for l in links}
    for j in model.joints:
        if j["type"] == "fixed":
            w("| `%s` | `%s` | %s | (%s) | (%s) | %s |"
              % (j["child"], j["name"], j["parent"], fvec(j["xyz"], 4).replace(" ", ", "),
                 fvec(j["rpy"], 4).replace(" ", ", "),
                 notes[j["child"]] if j["child"] != "head" else "head (3 kg), rigid on the chest"))
    w("")
    w("## Postures (`assets/humanoid/postures.yaml`)")
    w("")
    w("Each posture gives `base_position` (pelvis origin in world [m]), `base_orientation` "
      "(quaternion **[w, x, y, z]**) and `joints` (all 31 angles [rad]). The generator solves "
      "them: leg inverse kinematics puts each sole at its target (the three ankle joints form a "
      "ZYX Euler triple that makes the foot exactly flat), and a Newton solve on the base "
      "position places the CoM. In `stand` the soles are at (0, +-%.2f, 0) and the CoM is "
      "%.2f m above the ground over the ankles; in the one-foot postures the supporting sole "
      "stays where it was in `stand`, the CoM is over its ankle, the supporting knee keeps its "
      "`stand` angle, and the other sole is lifted %.2f m straight up. Arms: shoulders "
      "abducted %.2f rad, elbows %.2f rad; torso joints zero (upright)."
      % (STANCE_HALF, COM_HEIGHT, SWING_LIFT, ARM_ABD, ELBOW_STAND))
    w("")
    w("| posture | support | base position [m] | CoM [m] | l_sole [m] | r_sole [m] "
      "| hip_fe / knee / ankle_fe (support side) [rad] |")
    w("|---|---|---|---|---|---|---|")
    for name, posture in postures.items():
        base_p, _, q, support = posture
        info = infos[name]
        p = support[0][:2]
        w("| `%s` | %s | (%s) | (%s) | (%s) | (%s) | %.4f / %.4f / %.4f |"
          % (name, ", ".join(support), fvec3(base_p), fvec3(info["com"]),
             fvec3(info["l_sole"][0]), fvec3(info["r_sole"][0]),
             q[p + "hip_fe"], q[p + "knee"], q[p + "ankle_fe"]))
    w("")
    w("In `stand` the stance width (distance between the sole centres) is %.2f m, the ankles "
      "are at (%s) and (%s), and the CoM projects to (%.4f, %.4f), i.e. %.3f m behind the toe "
      "edge and %.3f m in front of the heel edge."
      % (st["l_sole"][0][1] - st["r_sole"][0][1], fvec3(st["l_ankle"]), fvec3(st["r_ankle"]),
         clean(c[0]), clean(c[1]), FOOT_L - HEEL - c[0], HEEL + c[0]))
    w("")
    w("## Meshes")
    w("")
    w("| mesh | vertices | triangles | bounds in link frame [m] |")
    w("|---|---:|---:|---|")
    for name in sorted(meshes):
        m_ = meshes[name]
        lo, hi = m_.bounds()
        w("| `meshes/%s.obj` | %d | %d | (%s) .. (%s) |"
          % (name, len(m_.vertices), len(m_.faces), fvec(lo, 3).replace(" ", ", "),
             fvec(hi, 3).replace(" ", ", ")))
    w("")
    return "\n".join(out) + "\n"


def head_top(model, X):
    R, p = X["head"]
    return v_add(p, m_vec(R, (0.01, 0.0, 0.135 + 0.115)))[2]


# ---------------------------------------------------------------------------------------
# main
# ---------------------------------------------------------------------------------------


def generate():
    links, joints = build_robot()
    text = urdf_text(links, joints)
    model = Model(text)
    check_model(model)
    stand = solve_stand(model)
    solved = {"stand": stand,
              "one_foot_left": solve_one_foot(model, stand[0], stand[2], "l_", "r_"),
              "one_foot_right": solve_one_foot(model, stand[0], stand[2], "r_", "l_"),
              "stand_centered": solve_stand(model, CENTRE_X)}
    # verify the numbers as they are written, not as they were solved
    postures = {n: rounded_posture(model, p) for n, p in solved.items()}
    infos = {n: evaluate(model, n, p) for n, p in postures.items()}
    check_postures(model, postures, infos)
    meshes = make_meshes()
    referenced = set()
    for info in model.links.values():
        for v in info["el"].findall("visual"):
            g = v.find("geometry")[0]
            if g.tag == "mesh":
                referenced.add(os.path.splitext(os.path.basename(g.get("filename")))[0])
    assert referenced == set(meshes), "unused or missing meshes: %s" % (referenced ^ set(meshes))
    files = {"assets/humanoid/humanoid.urdf": text,
             "assets/humanoid/postures.yaml": yaml_text(model, postures, infos),
             "docs/humanoid.md": doc_text(model, links, postures, infos, meshes)}
    for name, m_ in meshes.items():
        files["assets/humanoid/meshes/%s.obj" % name] = m_.to_obj()
    return files, model, postures, infos


def summary(model, postures, infos):
    print("joints: %d revolute (%s ... %s)" % (len(model.revolute), model.revolute[0],
                                               model.revolute[-1]))
    print("total mass: %.6f kg" % model.total_mass)
    for name, (base_p, _, q, support) in postures.items():
        info = infos[name]
        print("%s: base [%s], CoM [%s] (height %.6f m), support %s"
              % (name, fvec3(base_p), fvec3(info["com"]), info["com"][2], ", ".join(support)))
        for p in ("l_", "r_"):
            pos, R = info[p + "sole"]
            print("  %ssole [%s] rpy [%s]  ankle [%s]" % (p, fvec3(pos), fvec3(rpy_from_r(R)),
                                                        fvec3(info[p + "ankle"])))
        print("  knees l %.4f r %.4f rad; min clearance %.4f m (%s)"
              % (q["l_knee"], q["r_knee"], min(info["gaps"].values()),
                 " / ".join(min(info["gaps"], key=info["gaps"].get))))
    st = infos["stand"]
    print("stance width: %.4f m; head top %.3f m" % (st["l_sole"][0][1] - st["r_sole"][0][1],
                                                     head_top(model, st["X"])))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                    help="repository root (default: the parent of tools/)")
    ap.add_argument("--check", action="store_true",
                    help="do not write; exit 1 if any generated file differs from the disk")
    args = ap.parse_args(argv)
    files, model, postures, infos = generate()
    summary(model, postures, infos)
    stale = []
    for rel, text in sorted(files.items()):
        path = os.path.join(args.root, rel)
        old = None
        if os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                old = f.read()
        if old == text:
            continue
        stale.append(rel)
        if not args.check:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            tmp = path + ".tmp"
            with open(tmp, "w", encoding="utf-8", newline="\n") as f:
                f.write(text)
            os.replace(tmp, path)
    if args.check:
        if stale:
            print("stale generated files: %s" % ", ".join(stale), file=sys.stderr)
            return 1
        print("all %d generated files are up to date" % len(files))
    else:
        print("wrote %d of %d files" % (len(stale), len(files)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
