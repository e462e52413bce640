#!/usr/bin/env python3
"""Writes the project's meshes (meshes/*.obj), the ARM5E URDF (worlds/robots/arm5e.urdf) and a
6-DOF test arm (worlds/robots/arm6.urdf: the ARM5E with a two-axis wrist, see arm6 below).

The arm's kinematics are the numbers of ../shared/FACTS.md (UWSim's g500ARM5.urdf, built on the
DH model of the ARM5E); its shapes approximate the real arm with boxes and cylinders at real
dimensions; link masses are ESTIMATES (the real ones are not published; the whole arm is roughly
29 kg in air) and inertias follow from the shapes at uniform density.

Run it again after changing a shape: `/usr/bin/python3 scripts/make_models.py` (plain Python).
The outputs are committed; nothing runs this at build time.
"""
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PI = math.pi

# ---------------------------------------------------------------- small rigid-transform helpers
def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]

def translation(x, y, z):
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]

def rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, 0],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, 0],
            [-sp, cp * sr, cp * cr, 0], [0, 0, 0, 1]]

def pose(xyz, r=(0, 0, 0)):
    return matmul(translation(*xyz), rpy(*r))

def apply(m, v):
    return tuple(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] + m[i][3] for i in range(3))

def frame_along(p0, p1):
    """A transform whose z axis runs from p0 to p1 (origin at p0), and the length."""
    d = [p1[i] - p0[i] for i in range(3)]
    length = math.sqrt(sum(c * c for c in d))
    z = [c / length for c in d]
    helper = [1, 0, 0] if abs(z[0]) < 0.9 else [0, 1, 0]
    x = [helper[1] * z[2] - helper[2] * z[1], helper[2] * z[0] - helper[0] * z[2], helper[0] * z[1] - helper[1] * z[0]]
    n = math.sqrt(sum(c * c for c in x))
    x = [c / n for c in x]
    y = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]]
    return [[x[0], y[0], z[0], p0[0]], [x[1], y[1], z[1], p0[1]], [x[2], y[2], z[2], p0[2]], [0, 0, 0, 1]], length

# ---------------------------------------------------------------- closed, outward-facing solids
class Mesh:
    def __init__(self):
        self.v, self.f = [], []

    def add(self, verts, faces, m):
        base = len(self.v)
        self.v += [apply(m, p) for p in verts]
        self.f += [tuple(base + i for i in face) for face in faces]
        return self

    def box(self, lo, hi, m=None):
        m = m or translation(0, 0, 0)
        (x0, y0, z0), (x1, y1, z1) = lo, hi
        v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0), (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
        return self.hexahedron(v, m)

    def hexahedron(self, v, m=None):
        """A convex solid of 8 vertices ordered as box's: a bottom quad counter-clockwise seen from
        above its top, then the top quad above it."""
        f = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
        return self.add(v, f, m or translation(0, 0, 0))

    def cylinder(self, radius, z0, z1, m=None, segments=24):
        """A closed cylinder along z of the frame m, from z0 to z1."""
        return self.tube(0.0, radius, z0, z1, m, segments)

    def tube(self, r_in, r_out, z0, z1, m=None, segments=24):
        """An annulus along z (a solid cylinder when r_in is 0)."""
        m = m or translation(0, 0, 0)
        v, f = [], []
        ring = [(math.cos(2 * PI * k / segments), math.sin(2 * PI * k / segments)) for k in range(segments)]
        for z in (z0, z1):
            v += [(r_out * c, r_out * s, z) for c, s in ring]
        if r_in > 0:
            for z in (z0, z1):
                v += [(r_in * c, r_in * s, z) for c, s in ring]
        else:
            v += [(0, 0, z0), (0, 0, z1)]
        n = segments
        for k in range(n):
            a, b = k, (k + 1) % n
            f += [(a, b, n + b), (a, n + b, n + a)]  # outer wall
            if r_in > 0:
                ia, ib = 2 * n + a, 2 * n + b
                f += [(ia, 3 * n + b, ib), (ia, 3 * n + a, 3 * n + b)]  # inner wall, facing the axis
                f += [(a, ia, ib), (a, ib, b)]  # bottom ring
                f += [(n + a, n + b, 3 * n + b), (n + a, 3 * n + b, 3 * n + a)]  # top ring
            else:
                f += [(2 * n, b, a), (2 * n + 1, n + a, n + b)]
        return self.add(v, f, m)

    def rod(self, p0, p1, radius, segments=20):
        m, length = frame_along(p0, p1)
        return self.cylinder(radius, 0.0, length, m, segments)

    def beam(self, p0, p1, half_w, half_h):
        """A box from p0 to p1 with a half_w × half_h cross-section."""
        m, length = frame_along(p0, p1)
        return self.box((-half_w, -half_h, 0.0), (half_w, half_h, length), m)

    def write(self, name, comment):
        path = os.path.join(ROOT, "meshes", name)
        with open(path, "w") as out:
            out.write("# panelsim mesh: %s\n# units: metres; written by scripts/make_models.py\n" % comment)
            for p in self.v:
                out.write("v %.6f %.6f %.6f\n" % p)
            for t in self.f:
                out.write("f %d %d %d\n" % tuple(i + 1 for i in t))

    # Mass properties of the closed mesh at uniform density (for the URDF's inertials).
    def mass_properties(self):
        vol, c, second = 0.0, [0.0] * 3, [[0.0] * 3 for _ in range(3)]
        for i, j, k in self.f:
            a, b, d = self.v[i], self.v[j], self.v[k]
            det = (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) + a[2] * (b[0] * d[1] - b[1] * d[0]))
            vol += det / 6.0
            for q in range(3):
                c[q] += det * (a[q] + b[q] + d[q]) / 24.0
            for p in range(3):
                for q in range(3):
                    second[p][q] += det / 120.0 * (2 * (a[p] * a[q] + b[p] * b[q] + d[p] * d[q]) + a[p] * b[q] + a[q] * b[p]
                                                    + a[p] * d[q] + a[q] * d[p] + b[p] * d[q] + b[q] * d[p])
        com = [x / vol for x in c]
        return vol, com, second

def inertia_about_com(mesh, mass):
    vol, com, s = mesh.mass_properties()
    rho = mass / vol
    cov = [[rho * s[p][q] - mass * com[p] * com[q] for q in range(3)] for p in range(3)]
    tr = cov[0][0] + cov[1][1] + cov[2][2]
    inertia = [[(tr if p == q else 0.0) - cov[p][q] for q in range(3)] for p in range(3)]
    return com, inertia

# ---------------------------------------------------------------- the ARM5E
# Joint origins of ../shared/FACTS.md (each in its parent link's frame).
ELBOW = (0.438492379277, 0.0614700067987, 0.0)
WRIST = (0.349117258152, 0.058023572508, 0.0)

def arm_links():
    links = {}
    links["part0"] = Mesh().cylinder(0.07, 0.0, 0.13)                       # mount casing, up into the hull
    m = Mesh().cylinder(0.065, -0.03, 0.06)                                 # slew housing
    m.box((0.0, -0.05, -0.045), (0.12, 0.05, 0.045))                        # bracket out to the shoulder
    links["part1"] = m
    m = Mesh().cylinder(0.05, -0.05, 0.05)                                  # shoulder hub (about z)
    m.beam((0.03, 0.004, 0.0), (ELBOW[0] - 0.03, ELBOW[1] - 0.004, 0.0), 0.035, 0.035)  # upper arm and its actuator
    links["part2"] = m
    m = Mesh().cylinder(0.045, -0.045, 0.045)                               # elbow hub
    m.beam((0.03, 0.005, 0.0), (WRIST[0] - 0.02, WRIST[1] - 0.003, 0.0), 0.03, 0.03)  # forearm
    links["part3"] = m
    m = Mesh().cylinder(0.045, -0.02, 0.03)                                 # wrist roll housing (about the tool z)
    m.box((-0.05, -0.035, 0.02), (0.05, 0.035, 0.045))                      # palm carrying the jaw hinges
    links["part4_base"] = m
    # Jaws: hinged at x = ∓0.04 on the palm; closed (opening 0) the fingers meet on the centre line.
    # Each finger starts 3 cm above its hinge, on a strut along its outer edge: hinged at the outside,
    # a finger down to its hinge would close the V at its root even when open, and the 30 mm
    # hot-stab handle could not reach the manipulation waypoint. (The strut is a touch narrower and
    # longer than the cut-out, so the two boxes share no vertex and stay two convex pieces.)
    m = Mesh().box((0.0, -0.029, 0.0), (0.015, 0.029, 0.032))
    m.box((0.0, -0.03, 0.03), (0.04, 0.03, 0.105))
    links["part4_jaw1"] = m
    m = Mesh().box((-0.015, -0.029, 0.0), (0.0, 0.029, 0.032))
    m.box((-0.04, -0.03, 0.03), (0.0, 0.03, 0.105))
    m.box((0.0, -0.05, 0.01), (0.006, 0.05, 0.11))                          # 100 mm plate: 80 mm marker, 10 mm quiet zone
    links["part4_jaw2"] = m
    return links

MASSES = {"part0": 5.0, "part1": 4.0, "part2": 8.0, "part3": 6.0, "part4_base": 3.5, "part4_jaw1": 0.4, "part4_jaw2": 0.45}

def fmt(x):
    return ("%.12g" % x) if abs(x) > 1e-12 else "0"

def urdf_writers(links, masses, mesh_file):
    """The <link> and <joint> writers of a URDF whose links are `links` (meshes in the link frame)."""
    def inertial(name):
        com, I = inertia_about_com(links[name], masses[name])
        return ("    <inertial>\n      <origin xyz=\"%s %s %s\" rpy=\"0 0 0\"/>\n      <mass value=\"%s\"/>\n"
                "      <inertia ixx=\"%s\" ixy=\"%s\" ixz=\"%s\" iyy=\"%s\" iyz=\"%s\" izz=\"%s\"/>\n    </inertial>\n"
                % (fmt(com[0]), fmt(com[1]), fmt(com[2]), fmt(masses[name]), fmt(I[0][0]), fmt(I[0][1]), fmt(I[0][2]),
                   fmt(I[1][1]), fmt(I[1][2]), fmt(I[2][2])))

    def link(name):
        mesh = "../../meshes/%s" % mesh_file(name)
        geo = "      <geometry><mesh filename=\"%s\"/></geometry>\n" % mesh
        return ("  <link name=\"%s\">\n%s    <visual>\n%s    </visual>\n    <collision>\n%s    </collision>\n  </link>\n"
                % (name, inertial(name), geo, geo))

    def joint(name, kind, parent, child, xyz, r, axis=None, limit=None, mimic=None):
        s = "  <joint name=\"%s\" type=\"%s\">\n    <parent link=\"%s\"/>\n    <child link=\"%s\"/>\n" % (name, kind, parent, child)
        s += "    <origin xyz=\"%s\" rpy=\"%s\"/>\n" % (" ".join(fmt(c) for c in xyz), " ".join(fmt(c) for c in r))
        if axis:
            s += "    <axis xyz=\"%s\"/>\n" % " ".join(fmt(c) for c in axis)
        if limit:
            s += "    <limit lower=\"%s\" upper=\"%s\" effort=\"%s\" velocity=\"%s\"/>\n" % tuple(fmt(c) for c in limit)
        if mimic:
            s += "    <mimic joint=\"%s\" multiplier=\"1\" offset=\"0\"/>\n" % mimic
        return s + "  </joint>\n"

    return link, joint

def write_urdf(links):
    link, joint = urdf_writers(links, MASSES, lambda name: "arm5e_%s.obj" % name)
    out = ["<?xml version=\"1.0\"?>\n",
           "<!-- ARM5E (CSIP Light-Weight ARM5E) for panelsim. Written by scripts/make_models.py; edit that script,\n"
           "     not this file. Kinematics: ../shared/FACTS.md (UWSim g500ARM5.urdf, on the DH model of the ARM5E).\n"
           "     Link masses are ESTIMATES (not published; whole arm about 29 kg in air); inertias follow from the\n"
           "     collision meshes at uniform density. Efforts and velocities are estimates too. -->\n",
           "<robot name=\"arm5e\">\n",
           "  <link name=\"base_link\"/>\n"]
    out.append(joint("base_link_to_part0", "fixed", "base_link", "part0", (0, 0, 0), (0, 0, 0)))
    out.append(link("part0"))
    out.append("  <link name=\"kinematic_base\"/>\n")
    out.append(joint("part0_to_kinematic_base", "fixed", "part0", "kinematic_base", (0, 0, 0.13), (0, 0, 0)))
    out.append(link("part1"))
    out.append(joint("Slew", "revolute", "kinematic_base", "part1", (0, 0, 0), (0, 0, 0), (0, 0, 1), (-PI / 2, 0.5488, 60, 1.0)))
    out.append(link("part2"))
    out.append(joint("Shoulder", "revolute", "part1", "part2", (0.08052, 0, 0), (PI / 2, 0, 0), (0, 0, 1), (0, 1.58665, 120, 1.0)))
    out.append(link("part3"))
    out.append(joint("Elbow", "revolute", "part2", "part3", ELBOW, (0, 0, 0.139277274), (0, 0, 1), (0, 2.15294, 80, 1.0)))
    out.append(link("part4_base"))
    # The wrist has no limit in the URDF of UWSim; the arm's controller keeps it within ±π.
    out.append(joint("JawRotate", "revolute", "part3", "part4_base", WRIST, (PI / 2, 0, 1.972222055), (0, 0, 1), (-PI, PI, 15, 1.0)))
    out.append("  <link name=\"end_effector\"/>\n")
    out.append(joint("part4_base_to_end_effector", "fixed", "part4_base", "end_effector", (0, 0, 0.1485), (0, 0, 0)))
    out.append(link("part4_jaw1"))
    out.append(joint("JawOpening", "revolute", "part4_base", "part4_jaw1", (-0.04, 0, 0.045), (0, 0, 0), (0, -1, 0), (-0.05816, 1.337696, 10, 1.0)))
    out.append(link("part4_jaw2"))
    out.append(joint("JawOpeningMimic", "revolute", "part4_base", "part4_jaw2", (0.04, 0, 0.045), (0, 0, 0), (0, 1, 0),
                     (-0.05816, 1.337696, 10, 1.0), mimic="JawOpening"))
    out.append("</robot>\n")
    with open(os.path.join(ROOT, "worlds", "robots", "arm5e.urdf"), "w") as f:
        f.write("".join(out))

# ---------------------------------------------------------------- the 6-DOF test arm
# The ARM5E's slew, shoulder and elbow, then a two-axis wrist before its roll: wrist_pitch (about
# the elbow's axis) and wrist_yaw (across the arm's plane), 35 mm apart, ending where the ARM5E's
# wrist is, so that with both at 0 the tool is where the ARM5E's is (its postures with two zeros
# added work). Its own link and joint names, so that a world for it must name them (base_link,
# tip_link, the gripper marker's link). wrist_yaw's effort is 0 (not known): panelsim's rule
# sizes it (worlds/README.md, "Another arm"); wrist_roll is continuous without a <limit>.
TOOL_ANGLE = 1.972222055 - PI / 2             # the tool axis in the forearm's plane (ARM5E JawRotate's yaw − 90°)
TOOL_AXIS = (math.cos(TOOL_ANGLE), math.sin(TOOL_ANGLE), 0.0)
WRIST_PITCH = tuple(WRIST[i] - 0.07 * TOOL_AXIS[i] for i in range(3))

def arm6_links(arm5e):
    links = {name: arm5e[part] for name, part in (("base_link", "part0"), ("link1", "part1"), ("link2", "part2"),
                                                  ("palm", "part4_base"), ("jaw_lower", "part4_jaw1"), ("jaw_upper", "part4_jaw2"))}
    m = Mesh().cylinder(0.045, -0.045, 0.045)                               # elbow hub
    end = tuple(WRIST_PITCH[i] - 0.04 * TOOL_AXIS[i] for i in range(3))
    m.beam((0.03, 0.005, 0.0), end, 0.03, 0.03)                             # forearm, to the wrist's pitch hub
    links["link3"] = m
    m = Mesh().cylinder(0.035, -0.035, 0.035)                               # pitch hub (about z)
    m.beam((0.0, 0.0, 0.0), (0.02 * TOOL_AXIS[0], 0.02 * TOOL_AXIS[1], 0.0), 0.025, 0.025)
    links["link4"] = m
    links["link5"] = Mesh().cylinder(0.03, -0.03, 0.03, rpy(PI / 2, 0, 0))  # yaw hub (about its y)
    return links

ARM6_MASSES = {"base_link": 5.0, "link1": 4.0, "link2": 8.0, "link3": 5.0, "link4": 0.8, "link5": 0.7, "palm": 3.5,
               "jaw_lower": 0.4, "jaw_upper": 0.45}
ARM6_MESHES = {"base_link": "arm5e_part0.obj", "link1": "arm5e_part1.obj", "link2": "arm5e_part2.obj", "palm": "arm5e_part4_base.obj",
               "jaw_lower": "arm5e_part4_jaw1.obj", "jaw_upper": "arm5e_part4_jaw2.obj"}

def write_arm6_urdf(links):
    link, joint = urdf_writers(links, ARM6_MASSES, lambda name: ARM6_MESHES.get(name, "arm6_%s.obj" % name))
    out = ["<?xml version=\"1.0\"?>\n",
           "<!-- A 6-DOF test arm for panelsim (issue 15): the ARM5E of arm5e.urdf with a two-axis wrist added before\n"
           "     its roll. Written by scripts/make_models.py; edit that script, not this file. Not a real arm:\n"
           "     masses and efforts are estimates; wrist_yaw's effort is 0 (unknown) on purpose. -->\n",
           "<robot name=\"arm6\">\n"]
    out.append(link("base_link"))
    out.append("  <link name=\"arm_base\"/>\n")
    out.append(joint("base_link_to_arm_base", "fixed", "base_link", "arm_base", (0, 0, 0.13), (0, 0, 0)))
    out.append(link("link1"))
    out.append(joint("slew", "revolute", "arm_base", "link1", (0, 0, 0), (0, 0, 0), (0, 0, 1), (-PI / 2, 0.5488, 60, 1.0)))
    out.append(link("link2"))
    out.append(joint("shoulder", "revolute", "link1", "link2", (0.08052, 0, 0), (PI / 2, 0, 0), (0, 0, 1), (0, 1.58665, 120, 1.0)))
    out.append(link("link3"))
    out.append(joint("elbow", "revolute", "link2", "link3", ELBOW, (0, 0, 0.139277274), (0, 0, 1), (0, 2.15294, 80, 1.0)))
    out.append(link("link4"))
    out.append(joint("wrist_pitch", "revolute", "link3", "link4", WRIST_PITCH, (0, 0, 0), (0, 0, 1), (-1.5, 1.5, 30, 1.0)))
    out.append(link("link5"))
    out.append(joint("wrist_yaw", "revolute", "link4", "link5", (0.035 * TOOL_AXIS[0], 0.035 * TOOL_AXIS[1], 0), (0, 0, TOOL_ANGLE), (0, 1, 0),
                     (-1.2, 1.2, 0, 1.0)))
    out.append(link("palm"))
    out.append(joint("wrist_roll", "continuous", "link5", "palm", (0.035, 0, 0), (PI / 2, 0, PI / 2), (0, 0, 1)))
    out.append("  <link name=\"tool\"/>\n")
    out.append(joint("palm_to_tool", "fixed", "palm", "tool", (0, 0, 0.1485), (0, 0, 0)))
    out.append(link("jaw_lower"))
    out.append(joint("jaw", "revolute", "palm", "jaw_lower", (-0.04, 0, 0.045), (0, 0, 0), (0, -1, 0), (-0.05816, 1.337696, 10, 1.0)))
    out.append(link("jaw_upper"))
    out.append(joint("jaw_mimic", "revolute", "palm", "jaw_upper", (0.04, 0, 0.045), (0, 0, 0), (0, 1, 0),
                     (-0.05816, 1.337696, 10, 1.0), mimic="jaw"))
    out.append("</robot>\n")
    with open(os.path.join(ROOT, "worlds", "robots", "arm6.urdf"), "w") as f:
        f.write("".join(out))

# ---------------------------------------------------------------- the panel and its devices
# The valve's object frame (z into the panel) as the worlds' default places it (src/model/world_spec.hpp).
VALVE_pMo = pose((0.144, -0.17, 0.1018), (PI - 0.25, 0, PI / 2))
MARKER_PLATES = [pose((0.27, -0.24, 0.04), (-PI / 4, 0, 0)), pose((-0.149, -0.31, 0.04), (-PI / 4, 0, 0))]

def panel():
    m = Mesh().box((-0.5, -0.4, -0.02), (0.5, 0.4, 0.0))        # 1.0 × 0.8 m board, front face at z = 0
    # The valve's boss: from the end of its stem (9.7 cm behind the handle front) into the board.
    m.cylinder(0.03, 0.097, 0.2, VALVE_pMo)
    for plate in MARKER_PLATES:                                  # 45° plates carrying the object markers
        m.box((-0.055, -0.055, -0.007), (0.055, 0.055, -0.001), plate)
        m.box((-0.01, -0.055, -0.06), (0.01, -0.03, -0.007), plate)   # the plate's strut to the board
    return m

def valve_handle():
    # In the object frame: a T-bar 8 cm long (Ø 14 mm) across y at the front, on a 9 cm stem (Ø 20 mm).
    # Closed, the bar lies level, across the jaws, which open up and down (the object's x is up).
    m = Mesh().rod((0, -0.04, 0.007), (0, 0.04, 0.007), 0.007)
    m.cylinder(0.01, 0.007, 0.097)
    return m

def hotstab_connector():
    # Seated, in the object frame: handle (the grasp zone, 0-9 cm), a collar that stops at the
    # socket face, and the probe that sits 12 cm deep in the socket.
    m = Mesh().cylinder(0.015, 0.0, 0.09)
    m.cylinder(0.025, 0.09, 0.10)
    m.cylinder(0.015, 0.10, 0.22)
    return m

def hotstab_socket(sectors=16, slit=1e-4):
    # The receptacle: a housing Ø 90 mm from the face at 10 cm to 26 cm around a bore (Ø 34 mm for
    # the Ø 30 mm probe) whose floor, at 22 cm, the seated probe's tip rests on; entered through a
    # bell mouth: a 30° lead-in cone from Ø 80 mm at the face down to the bore, so that a probe up
    # to 25 mm off the axis lands on the cone (the collar, Ø 50 mm, passes it). Written as
    # convex pieces, a sector of the cone and one of the bore wall at each of `sectors` angles, kept
    # apart by a slit (0.1 mm) so that no two share an edge: the physics collides with each
    # piece's hull, and a closed tube would be one piece whose hull is a solid cylinder. Each inner
    # face is a flat at the bore's (or the cone's) radius.
    face, floor, end, r_out, r_bore, r_mouth = 0.10, 0.22, 0.26, 0.045, 0.017, 0.040
    throat = face + (r_mouth - r_bore) / math.tan(math.radians(30.0))
    half = PI / sectors
    m = Mesh()
    for k in range(sectors):
        a0 = 2 * PI * k / sectors + slit / r_out
        a1 = 2 * PI * (k + 1) / sectors - slit / r_out
        def ring(r_in, z):  # inner flat at r_in, then the outer wall, counter-clockwise seen from +z
            r_v = r_in / math.cos(half)
            return [(r_v * math.cos(a0), r_v * math.sin(a0), z), (r_out * math.cos(a0), r_out * math.sin(a0), z),
                    (r_out * math.cos(a1), r_out * math.sin(a1), z), (r_v * math.cos(a1), r_v * math.sin(a1), z)]
        m.hexahedron(ring(r_mouth, face) + ring(r_bore, throat))              # the lead-in cone
        m.hexahedron(ring(r_bore, throat + slit) + ring(r_bore, end))         # the bore wall
    return m.cylinder(r_bore, floor, end)                                      # the floor

def protective_bar():
    # A guard rail for worlds/tank_obstacle.yaml: a bar 40 cm long (Ø 30 mm) along x, on two
    # standoffs (Ø 20 mm) reaching back 20 cm along -z to the panel face it is bolted to.
    m = Mesh().rod((-0.2, 0, 0), (0.2, 0, 0), 0.015)
    for x in (-0.19, 0.19):
        m.rod((x, 0, 0), (x, 0, -0.2), 0.01)
    return m

def hull():
    # Girona 500 envelope, 1.5 × 1.0 × 1.0 m, centred on its centre of gravity (0, 0, 0.05) of the
    # vehicle frame. Its underside is then 5 cm above the arm's shoulder hub (the arm base hangs at
    # z = -0.55); centred on the frame origin it would graze the hub, which made every collision
    # check of the shoulder against the hull a near-contact.
    return Mesh().box((-0.75, -0.5, -0.45), (0.75, 0.5, 0.55))

def main():
    os.makedirs(os.path.join(ROOT, "meshes"), exist_ok=True)
    os.makedirs(os.path.join(ROOT, "worlds", "robots"), exist_ok=True)
    links = arm_links()
    for name, mesh in links.items():
        mesh.write("arm5e_%s.obj" % name, "ARM5E link %s, in the link frame" % name)
    write_urdf(links)
    arm6 = arm6_links(links)
    for name in ("link3", "link4", "link5"):
        arm6[name].write("arm6_%s.obj" % name, "6-DOF test arm link %s, in the link frame" % name)
    write_arm6_urdf(arm6)
    panel().write("panel.obj", "panel board with valve boss and marker plates, in the panel frame")
    valve_handle().write("valve_handle.obj", "valve T-bar handle and stem, in the valve object frame")
    hotstab_connector().write("hotstab_connector.obj", "hot-stab connector, seated, in its object frame")
    hotstab_socket().write("hotstab_socket.obj", "hot-stab receptacle housing, in the hot-stab object frame")
    hull().write("girona500_hull.obj", "Girona 500 hull envelope, in the vehicle frame")
    protective_bar().write("protective_bar.obj", "protective bar on standoffs, in its own frame (worlds/tank_obstacle.yaml)")

if __name__ == "__main__":
    main()
