"""Independent checks of robots/franka_panda/spheres.json against the package's collision geometry.

Everything is re-derived here from the URDF, the SRDF and the meshes; the file's "stats" are not trusted. The
distance and inside tests are implemented independently of the generator (trimesh's closest-point routine and a
Moller-Trumbore ray-parity count), so a bug in the generator's own geometry code cannot hide itself.
"""

from __future__ import annotations

import importlib.util
import itertools
import json
import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import trimesh

from tiptop_warp.robot.urdf import JOINT_FIXED, JOINT_PRISMATIC, JOINT_REVOLUTE, parse_urdf

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROBOT_DIR = os.path.join(REPO, "robots", "franka_panda")
SPHERES = os.path.join(ROBOT_DIR, "spheres.json")

EPS = 1e-9
LINKS = ["panda_link0", "panda_link1", "panda_link2", "panda_link3", "panda_link4", "panda_link5", "panda_link6",
         "panda_link7", "panda_hand", "panda_leftfinger", "panda_rightfinger"]
MOVING = LINKS[1:]
FINE = ("panda_hand", "panda_leftfinger", "panda_rightfinger")
# [m] coverage (mesh point to the spheres) and excess (sphere point beyond the mesh) bounds: a few millimetres on
# the hand and fingers, about a centimetre on the arm links
MAX_GAP = {name: 0.006 if name in FINE else 0.010 for name in LINKS}
MAX_EXCESS = {name: 0.0065 if name in FINE else 0.0105 for name in LINKS}


def _load_generator():
    spec = importlib.util.spec_from_file_location("generate_spheres", os.path.join(ROBOT_DIR, "generate_spheres.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


gen = _load_generator()  # used only to locate the package and for the reproduction test


@pytest.fixture(scope="module")
def doc():
    with open(SPHERES) as f:
        return json.load(f)


@pytest.fixture(scope="module")
def share():
    return gen.package_share_dir()  # locating the package is not what is tested


@pytest.fixture(scope="module")
def tree(share):
    return parse_urdf(os.path.join(share, gen.URDF_REL), package_dirs={gen.PACKAGE: share})


@pytest.fixture(scope="module")
def spheres(doc):
    return {name: np.asarray(s, float).reshape(-1, 4) for name, s in doc["links"].items()}


# ------------------------------------------------------------------------------------------------------------------
# Independent geometry
# ------------------------------------------------------------------------------------------------------------------

def _mesh(g) -> trimesh.Trimesh:
    m = trimesh.load(g.mesh_path, force="mesh")  # STL: process=True merges duplicate vertices
    m.apply_transform(g.link_from_geom)
    return m


def _box_points(g, n: int = 11) -> np.ndarray:
    """Corners plus an n x n grid on every face (edges included) of a box, in the link frame."""
    h = np.asarray(g.size, float) / 2.0
    t = np.linspace(-1.0, 1.0, n)
    U, V = np.meshgrid(t, t, indexing="ij")
    U, V = U.ravel(), V.ravel()
    pts = [np.array(list(itertools.product([-1, 1], repeat=3)), float)]
    for ax in range(3):
        a, b = [k for k in range(3) if k != ax]
        for sgn in (-1.0, 1.0):
            f = np.zeros((len(U), 3))
            f[:, ax], f[:, a], f[:, b] = sgn, U, V
            pts.append(f)
    local = np.concatenate(pts) * h
    T = g.link_from_geom
    return local @ T[:3, :3].T + T[:3, 3]


def _box_depth(g, c: np.ndarray) -> np.ndarray:
    """Signed depth of points inside a box (positive inside): min over axes of half-extent - |local coordinate|."""
    T = g.link_from_geom
    local = (c - T[:3, 3]) @ T[:3, :3]
    return np.min(np.asarray(g.size, float) / 2.0 - np.abs(local), axis=1)


def _mesh_distance(m: trimesh.Trimesh, pts: np.ndarray) -> np.ndarray:
    """Unsigned distance to the surface by trimesh's per-triangle closest point, brute force over all triangles."""
    tris = np.asarray(m.triangles)
    nP, nT = len(pts), len(tris)
    cp = trimesh.triangles.closest_point(np.tile(tris, (nP, 1, 1)), np.repeat(pts, nT, axis=0))
    return np.linalg.norm(cp - np.repeat(pts, nT, axis=0), axis=1).reshape(nP, nT).min(axis=1)


def _crossings(m: trimesh.Trimesh, origin: np.ndarray, direction: np.ndarray) -> int:
    """Number of triangles a ray crosses (Moller-Trumbore)."""
    tris = np.asarray(m.triangles)
    v0, e1, e2 = tris[:, 0], tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]
    p = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-15
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = origin - v0
    u = np.einsum("ij,ij->i", s, p) * inv
    q = np.cross(s, e1)
    v = (q @ direction) * inv
    t = np.einsum("ij,ij->i", e2, q) * inv
    return int(np.sum(ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)))


def _inside(m: trimesh.Trimesh, pts: np.ndarray) -> np.ndarray:
    dirs = np.array([[0.3713, 0.5219, 0.7681], [-0.6324, 0.2178, -0.7435], [0.1173, -0.9651, 0.2341]])
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    out = []
    for p in pts:
        votes = [_crossings(m, p, d) % 2 == 1 for d in dirs]
        assert len(set(votes)) == 1, f"ray parity disagrees for {p}"
        out.append(votes[0])
    return np.array(out)


def _gap(pts: np.ndarray, s: np.ndarray) -> np.ndarray:
    return np.maximum(0.0, (np.linalg.norm(pts[:, None] - s[None, :, :3], axis=-1) - s[None, :, 3]).min(axis=1))


# ------------------------------------------------------------------------------------------------------------------
# Tests
# ------------------------------------------------------------------------------------------------------------------

def test_format(doc, spheres):
    assert doc["robot"] == "franka_panda"
    assert doc["generator"] == "robots/franka_panda/generate_spheres.py"
    for key in ("parameters", "links", "self_collision_link_pairs", "stats"):
        assert key in doc
    assert sorted(spheres) == sorted(LINKS)
    for name, s in spheres.items():
        assert len(s) > 0 and np.all(s[:, 3] > 0), name
        assert np.allclose(s * 1e4, np.round(s * 1e4), atol=1e-6), f"{name}: not rounded to 0.1 mm"


def test_links_exist_in_urdf(tree, spheres):
    for name in spheres:
        assert name in tree.link_names
        assert tree.collisions[name], f"{name} has spheres but no collision geometry"


def test_sphere_count(spheres):
    assert sum(len(spheres[n]) for n in MOVING) >= 50


@pytest.mark.parametrize("link", LINKS)
def test_coverage(tree, spheres, link):
    s = spheres[link]
    for g in tree.collisions[link]:
        if g.kind == "mesh":
            m = _mesh(g)
            pts = np.asarray(m.vertices)
            worst = _gap(pts, s).max()
            assert worst <= MAX_GAP[link] + EPS, f"{link}: a mesh vertex is {1000 * worst:.2f} mm from the spheres"
            # not part of the stated bound, but the face interiors should be covered as well
            surf = trimesh.sample.sample_surface(m, 2000, seed=0)[0]
            worst = _gap(surf, s).max()
            assert worst <= MAX_GAP[link] + EPS, f"{link}: a surface point is {1000 * worst:.2f} mm from the spheres"
        elif g.kind == "box":
            worst = _gap(_box_points(g), s).max()
            assert worst <= MAX_GAP[link] + EPS, f"{link}: a box point is {1000 * worst:.2f} mm from the spheres"
        else:
            pytest.fail(f"{link}: unexpected geometry {g.kind}")


@pytest.mark.parametrize("link", LINKS)
def test_excess(tree, spheres, link):
    """Centre inside at depth d => the sphere reaches at most r - d beyond the geometry; require <= MAX_EXCESS.

    With several geometries the depth in their union is at least the largest per-geometry depth, so using that
    maximum keeps the bound valid."""
    s = spheres[link]
    depth = np.full(len(s), -np.inf)
    for g in tree.collisions[link]:
        if g.kind == "mesh":
            m = _mesh(g)
            assert m.is_watertight
            d = np.where(_inside(m, s[:, :3]), _mesh_distance(m, s[:, :3]), -np.inf)
        else:
            d = _box_depth(g, s[:, :3])
        depth = np.maximum(depth, d)
    assert np.all(depth > 0.0), f"{link}: centres outside the geometry: {s[depth <= 0]}"
    excess = s[:, 3] - depth
    assert excess.max() <= MAX_EXCESS[link] + EPS, f"{link}: excess {1000 * excess.max():.2f} mm"


def _bodies(urdf_file):
    """Each link's rigid body (fixed joints collapsed) and each body's parent body, from the URDF XML."""
    root = ET.parse(urdf_file).getroot()
    up = {j.find("child").get("link"): (j.find("parent").get("link"), j.get("type")) for j in root.findall("joint")}

    def body(link):
        while link in up and up[link][1] == "fixed":
            link = up[link][0]
        return link

    links = [l.get("name") for l in root.findall("link")]
    parent_body = {body(l): (body(up[body(l)][0]) if body(l) in up else None) for l in links}
    return {l: body(l) for l in links}, parent_body


def _srdf_pairs(srdf_file, reasons):
    root = ET.parse(srdf_file).getroot()
    return {frozenset((e.get("link1"), e.get("link2"))) for e in root.findall("disable_collisions")
            if e.get("reason") in reasons}


def test_pairs_not_adjacent_nor_disabled(doc, share, spheres):
    body, parent_body = _bodies(os.path.join(share, gen.URDF_REL))
    assert body["panda_hand"] == body["panda_link7"]                   # link7 -> link8 -> hand, all fixed
    assert parent_body[body["panda_leftfinger"]] == body["panda_link7"]
    disabled = _srdf_pairs(os.path.join(share, gen.SRDF_REL), ("Adjacent", "Default"))
    seen = set()
    for a, b in doc["self_collision_link_pairs"]:
        key = frozenset((a, b))
        assert a != b and key not in seen, (a, b)
        seen.add(key)
        assert a in spheres and b in spheres, (a, b)
        ba, bb = body[a], body[b]
        assert ba != bb and parent_body[ba] != bb and parent_body[bb] != ba, f"adjacent pair {a} - {b}"
        assert key not in disabled, f"SRDF disables {a} - {b} as Adjacent/Default"


def _fk(tree, q: dict[str, float]) -> dict[str, np.ndarray]:
    """World-from-link transforms by walking the KinematicTree (independent of pytorch_kinematics)."""
    out = {}
    for i, name in enumerate(tree.link_names):
        p = tree.parent[i]
        if p < 0:
            out[name] = np.eye(4)
            continue
        J = np.eye(4)
        v = q.get(tree.joint_names[i], 0.0)
        ax = tree.joint_axis[i]
        if tree.joint_type[i] == JOINT_REVOLUTE:
            K = np.array([[0, -ax[2], ax[1]], [ax[2], 0, -ax[0]], [-ax[1], ax[0], 0]])
            J[:3, :3] = np.eye(3) + np.sin(v) * K + (1 - np.cos(v)) * K @ K
        elif tree.joint_type[i] == JOINT_PRISMATIC:
            J[:3, 3] = v * ax
        else:
            assert tree.joint_type[i] == JOINT_FIXED
        out[name] = out[tree.link_names[p]] @ tree.parent_from_joint[i] @ J
    return out


def test_pairs_complete_at_home(doc, share, tree, spheres):
    """The pair list is every admissible pair that is collision-free (spheres) at the SRDF default pose, fingers
    fully open."""
    root = ET.parse(os.path.join(share, gen.SRDF_REL)).getroot()
    gs = [g for g in root.findall("group_state") if g.get("name") == "default"][0]
    q = {j.get("name"): float(j.get("value")) for j in gs.findall("joint")}
    q["panda_finger_joint1"] = q["panda_finger_joint2"] = 0.04
    T = _fk(tree, q)
    tcp = T["panda_hand_tcp"][:3, 3]
    assert np.allclose(tcp, [0.3069, 0.0, 0.4869], atol=2e-3), tcp   # the well-known Panda ready pose
    world = {n: s[:, :3] @ T[n][:3, :3].T + T[n][:3, 3] for n, s in spheres.items()}
    body, parent_body = _bodies(os.path.join(share, gen.URDF_REL))
    disabled = _srdf_pairs(os.path.join(share, gen.SRDF_REL), ("Adjacent", "Default"))
    expected = set()
    for a, b in itertools.combinations(LINKS, 2):
        ba, bb = body[a], body[b]
        if ba == bb or parent_body[ba] == bb or parent_body[bb] == ba or frozenset((a, b)) in disabled:
            continue
        clearance = (np.linalg.norm(world[a][:, None] - world[b][None], axis=-1)
                     - spheres[a][:, None, 3] - spheres[b][None, :, 3]).min()
        if clearance > 0.0:
            expected.add(frozenset((a, b)))
    got = {frozenset(p) for p in doc["self_collision_link_pairs"]}
    assert got == expected, (sorted(map(sorted, got - expected)), sorted(map(sorted, expected - got)))
    # the SRDF "Never" pairs are kept (unless adjacent after collapsing fixed joints)
    never = _srdf_pairs(os.path.join(share, gen.SRDF_REL), ("Never",))
    for key in never:
        a, b = sorted(key)
        if a in spheres and b in spheres and body[a] != body[b] and parent_body[body[a]] != body[b] \
                and parent_body[body[b]] != body[a]:
            assert key in got, f"Never pair {a} - {b} missing"


@pytest.mark.parametrize("link", ["panda_link7", "panda_hand", "panda_leftfinger", "panda_rightfinger"])
def test_generator_reproduces_file(tree, spheres, link):
    """The generator's fitting, rerun in-process on the cheap links, gives exactly the committed spheres."""
    geoms = gen.link_meshes(tree, link)
    tol, deltas = gen.link_fit(link)
    s, _ = gen.fit_link(geoms, deltas, tol)
    assert np.array_equal(np.round(s, 4), np.round(spheres[link], 4)), f"{link}: rerun the generator"


def _box_distance(g, pts: np.ndarray) -> np.ndarray:
    """Distance [m] from points outside a box to it (closed form in the box frame)."""
    T = g.link_from_geom
    local = (pts - T[:3, 3]) @ T[:3, :3]
    return np.linalg.norm(np.maximum(np.abs(local) - np.asarray(g.size, float) / 2.0, 0.0), axis=1)


def _inside_vote(m: trimesh.Trimesh, pts: np.ndarray) -> np.ndarray:
    """Ray parity, majority of three directions (points on sphere surfaces may graze an edge)."""
    dirs = np.array([[0.3713, 0.5219, 0.7681], [-0.6324, 0.2178, -0.7435], [0.1173, -0.9651, 0.2341]])
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    return np.array([sum(_crossings(m, p, d) % 2 for d in dirs) >= 2 for p in pts])


@pytest.mark.parametrize("link", LINKS)
def test_sampled_excess_against_the_meshes(tree, spheres, link):
    """No point of the union of spheres lies farther than MAX_EXCESS outside the link's collision geometry: 48
    points on every sphere surface (where the distance to a solid is largest over a ball), those outside every
    geometry measured to the nearest one (brute-force triangle distance, closed-form box distance)."""
    s = spheres[link]
    u = np.random.default_rng(0).normal(size=(48, 3))
    pts = (s[:, None, :3] + s[:, None, 3:] * (u / np.linalg.norm(u, axis=1, keepdims=True))[None]).reshape(-1, 3)
    outside = np.ones(len(pts), bool)
    for g in tree.collisions[link]:
        outside &= ~(_inside_vote(_mesh(g), pts) if g.kind == "mesh" else _box_depth(g, pts) > 0.0)
    far = pts[outside]
    dist = np.full(len(far), np.inf)
    for g in tree.collisions[link]:
        dist = np.minimum(dist, _mesh_distance(_mesh(g), far) if g.kind == "mesh" else _box_distance(g, far))
    worst = float(dist.max()) if len(far) else 0.0
    assert worst <= MAX_EXCESS[link], f"{link}: a sphere point lies {1000 * worst:.2f} mm outside the geometry"
