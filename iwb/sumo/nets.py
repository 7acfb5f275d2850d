"""SUMO networks as plain-XML sources and their netconvert build (docs/sumo.md section 6).

Every net NAME lives in ``sumo_nets/`` as ``NAME.nod.xml``, ``NAME.edg.xml``, ``NAME.con.xml``
and ``NAME.netccfg`` (the netconvert options); :func:`build` turns them into ``NAME.net.xml``
only when a source is newer. The sources are written by the generators below (checked in, so
users can read and edit them); curves of any radius come from :func:`write_curve`.

Conventions: x east, y north [m]; one car lane of ``LANE_WIDTH_M`` each way plus sidewalks of
``SIDEWALK_WIDTH_M``; sidewalks are lane index 0, so car lanes start at index 1.
This module runs netconvert and reads nets with sumolib; it never imports libsumo/traci.
"""

from __future__ import annotations

import itertools
import math
import subprocess
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from pathlib import Path

from iwb.core.params import AY_MAX_MPS2
from iwb.core.units import kmh_to_mps
from iwb.paths import project_dir
from iwb.sumo.backend import sumo_binary

LANE_WIDTH_M = 3.2
SIDEWALK_WIDTH_M = 2.0
CROSSING_WIDTH_M = 4.0
ARC_STEP_DEG = 0.5
"""Shape-point spacing on arcs (0.5 deg + precision 5 keeps lanes within ~1 cm; docs/sumo.md
section 4)."""
CURVE_CROSSING_DEG = 240.0
"""Arc angle from the curve's start to the crossing node, in the ego's direction [deg]."""
NETS_DIR = project_dir("sumo_nets")
DEFAULT_NETS = (
    "straight",
    "curve_r5",
    "curve_r10",
    "curve_r15",
    "curve_r20",
    "intersection",
    "intersection_cpta_r9",
    "intersection_cpta_r11.75",
    "intersection_cpta_r14.75",
)
SOURCE_SUFFIXES = (".nod.xml", ".edg.xml", ".con.xml", ".netccfg")
ROAD_SPEED_LIMIT_KMH = 130.0
"""Speed limit of the straight and intersection nets [km/h]: the scenario format's top car
speed (``Case.car_speed_kmh`` in (0, 130]), so that every case departs (SUMO refuses a
``departSpeed`` above the lane's limit). The distracted ego ignores limits after departure
(speed mode 0), so the limit changes no result. Curve nets keep their physical limit
(:func:`_curve_speed_limit`)."""
ROAD_SPEED_LIMIT_MPS = math.ceil(kmh_to_mps(ROAD_SPEED_LIMIT_KMH) * 1e5) / 1e5
"""The same [m/s], rounded up to the sources' 5 decimals (36.11112)."""
TLS_OPTIONS = (("tls.yellow.time", "3"), ("tls.minor-left.max-speed", "40"))
"""netconvert options that keep the intersections' signal plan that of a 50 km/h design:
netconvert derives yellow times [s] and protected left-turn phases from the approach speed
[m/s], which :data:`ROAD_SPEED_LIMIT_KMH` would otherwise change (7 s yellow, extra phases)."""


class NetError(RuntimeError):
    """A network could not be generated or built (message names the net and the cause)."""


# ----------------------------------------------------------------------------- XML writing


def _write_xml(path: Path, root: ET.Element) -> None:
    ET.indent(root)
    text = ET.tostring(root, encoding="unicode")
    path.write_text('<?xml version="1.0" encoding="UTF-8"?>\n' + text + "\n")


def _xml_number(value: float) -> str:
    return f"{value:.5f}".rstrip("0").rstrip(".")


def _shape(points: Iterable[tuple[float, float]]) -> str:
    return " ".join(f"{_xml_number(x)},{_xml_number(y)}" for x, y in points)


def _netccfg(path: Path, name: str, extra: Sequence[tuple[str, str]] = ()) -> None:
    root = ET.Element("configuration")
    inp = ET.SubElement(root, "input")
    for key, suffix in (("node-files", ".nod.xml"), ("edge-files", ".edg.xml")):
        ET.SubElement(inp, key, value=name + suffix)
    ET.SubElement(inp, "connection-files", value=name + ".con.xml")
    out = ET.SubElement(root, "output")
    ET.SubElement(out, "output-file", value=name + ".net.xml")
    proc = ET.SubElement(root, "processing")
    ET.SubElement(proc, "offset.disable-normalization", value="true")
    ET.SubElement(proc, "no-turnarounds", value="true")
    for key, value in extra:
        ET.SubElement(proc, key, value=value)
    ET.SubElement(ET.SubElement(root, "report"), "no-warnings", value="true")
    # --precision lives in the "output" section of netconvert's options.
    ET.SubElement(out, "precision", value="5")
    _write_xml(path, root)


def _node(root: ET.Element, node_id: str, x: float, y: float, kind: str = "priority") -> None:
    ET.SubElement(root, "node", id=node_id, x=_xml_number(x), y=_xml_number(y), type=kind)


def _edge(
    root: ET.Element,
    edge_id: str,
    src: str,
    dst: str,
    lanes: int = 1,
    shape: Sequence[tuple[float, float]] | None = None,
    length_m: float | None = None,
    speed_mps: float = ROAD_SPEED_LIMIT_MPS,
) -> None:
    attrs = {
        "id": edge_id,
        "from": src,
        "to": dst,
        "numLanes": str(lanes),
        "speed": _xml_number(speed_mps),
        "width": _xml_number(LANE_WIDTH_M),
        "sidewalkWidth": _xml_number(SIDEWALK_WIDTH_M),
    }
    if shape is not None:
        attrs["shape"] = _shape(shape)
    if length_m is not None:
        attrs["length"] = _xml_number(length_m)
    ET.SubElement(root, "edge", attrs)


# ----------------------------------------------------------------------------- generators


def write_straight(directory: Path = NETS_DIR, name: str = "straight") -> Path:
    """Thesis scenario 1 road: a straight two-way urban road along the x axis, one car lane each
    way plus sidewalks, split at node M = (0, 0) for a zebra crossing (pedestrian priority).
    Eastbound (ego) edges W->M->E; the eastbound car lane centre is y = -LANE_WIDTH_M / 2.
    Speed limit :data:`ROAD_SPEED_LIMIT_KMH`."""
    directory.mkdir(parents=True, exist_ok=True)
    nodes = ET.Element("nodes")
    _node(nodes, "W", -300.0, 0.0)
    _node(nodes, "M", 0.0, 0.0)
    _node(nodes, "E", 200.0, 0.0)
    _write_xml(directory / f"{name}.nod.xml", nodes)
    edges = ET.Element("edges")
    _edge(edges, "WM", "W", "M")
    _edge(edges, "MW", "M", "W")
    _edge(edges, "ME", "M", "E")
    _edge(edges, "EM", "E", "M")
    _write_xml(directory / f"{name}.edg.xml", edges)
    cons = ET.Element("connections")
    ET.SubElement(
        cons,
        "crossing",
        node="M",
        edges="ME EM",
        priority="true",
        width=_xml_number(CROSSING_WIDTH_M),
    )
    _write_xml(directory / f"{name}.con.xml", cons)
    _netccfg(directory / f"{name}.netccfg", name)
    return directory / f"{name}.netccfg"


def curve_name(radius_m: float) -> str:
    """Net name of the curve of radius ``radius_m`` (``curve_r5``, ``curve_r12.5``)."""
    return f"curve_r{_xml_number(radius_m)}"


def curve_point(radius_m: float, theta_rad: float, r_m: float) -> tuple[float, float]:
    """Point at arc angle theta on the circle of radius r_m about the curve's centre
    (0, -radius_m). theta = 0 is the origin, where the ego lane heads east; the ego turns right
    (clockwise), so its heading at theta is -theta."""
    return r_m * math.sin(theta_rad), -radius_m + r_m * math.cos(theta_rad)


def _arc(radius_m: float, r_m: float, deg0: float, deg1: float) -> list[tuple[float, float]]:
    n = max(1, round(abs(deg1 - deg0) / ARC_STEP_DEG))
    return [
        curve_point(radius_m, math.radians(deg0 + (deg1 - deg0) * i / n), r_m) for i in range(n + 1)
    ]


def write_curve(
    radius_m: float,
    directory: Path = NETS_DIR,
    lane_lengths_m: dict[str, float] | None = None,
    internal_arc_deg: dict[str, tuple[float, float]] | None = None,
) -> Path:
    """Thesis scenario 2 road: a two-way right-hand *ring* whose ego (clockwise) car-lane centre
    is exactly on ``radius_m`` about (0, -radius_m), so the ego can corner steadily for as long
    as a test needs (route ``C1 C2 C1 C2 ...``). Edge C1 runs A (0 deg of arc, the origin,
    heading east) -> X (240 deg), C2 runs X -> A (360 deg); ``-C1``/``-C2`` are the opposite
    direction. A zebra crossing sits on node X (radial, across C2/-C2).
    ``lane_lengths_m`` sets ``length=`` on the edges (docs/sumo.md section 4: all lanes get the
    edge's average length; the fix is the ego lane's own) and ``internal_arc_deg`` (per node)
    the arc angles spanned by the ego's internal lane there, which then gets an exact arc instead of
    netconvert's Bezier (10 cm off the circle at R = 10 m)."""
    if not (math.isfinite(radius_m) and radius_m >= 4.0):
        raise NetError(f"curve radius must be a number >= 4 m, got {radius_m!r}")
    name = curve_name(radius_m)
    directory.mkdir(parents=True, exist_ok=True)
    # Lanes lie right of the edge line: for the clockwise edge that is inwards, so the edge line
    # runs at radius + LANE_WIDTH/2 and its car lane (index 1, sidewalk 0 inside) centres on R.
    r_ref = radius_m + LANE_WIDTH_M / 2.0
    nodes = ET.Element("nodes")
    for node_id, deg in (("A", 0.0), ("X", CURVE_CROSSING_DEG)):
        x, y = curve_point(radius_m, math.radians(deg), r_ref)
        _node(nodes, node_id, x, y)
    _write_xml(directory / f"{name}.nod.xml", nodes)
    lengths = lane_lengths_m or {}
    edges = ET.Element("edges")
    c1 = _arc(radius_m, r_ref, 0.0, CURVE_CROSSING_DEG)
    c2 = _arc(radius_m, r_ref, CURVE_CROSSING_DEG, 360.0)
    v = _curve_speed_limit(radius_m)
    _edge(edges, "C1", "A", "X", shape=c1, length_m=lengths.get("C1"), speed_mps=v)
    _edge(edges, "-C1", "X", "A", shape=c1[::-1], length_m=lengths.get("C1"), speed_mps=v)
    _edge(edges, "C2", "X", "A", shape=c2, length_m=lengths.get("C2"), speed_mps=v)
    _edge(edges, "-C2", "A", "X", shape=c2[::-1], length_m=lengths.get("C2"), speed_mps=v)
    _write_xml(directory / f"{name}.edg.xml", edges)
    # Explicit radial crossing shape (netconvert's own is skewed by ~5 deg, and by 15 deg at 5 m).
    theta_c = math.radians(CURVE_CROSSING_DEG)
    crossing = [curve_point(radius_m, theta_c, r_ref + s * LANE_WIDTH_M) for s in (-1.0, 1.0)]
    cons = ET.Element("connections")
    ET.SubElement(
        cons,
        "crossing",
        node="X",
        edges="C2 -C2",
        priority="true",
        width=_xml_number(CROSSING_WIDTH_M),
        shape=_shape(crossing),
    )
    for node, (src, dst) in (("X", ("C1", "C2")), ("A", ("C2", "C1"))):
        attrs = {"from": src, "to": dst, "fromLane": "1", "toLane": "1"}
        if internal_arc_deg is not None and node in internal_arc_deg:
            attrs["shape"] = _shape(_arc(radius_m, radius_m, *internal_arc_deg[node]))
        ET.SubElement(cons, "connection", attrs)
    _write_xml(directory / f"{name}.con.xml", cons)
    _netccfg(directory / f"{name}.netccfg", name)
    return directory / f"{name}.netccfg"


def _curve_speed_limit(radius_m: float) -> float:
    """Posted limit [m/s]: lateral acceleration 9 m/s^2 (the profile's ay_max); the distracted
    ego ignores it (speedMode 0) but SUMO's own drivers respect it."""
    return round(math.sqrt(AY_MAX_MPS2 * radius_m), 2)


def write_intersection(
    directory: Path = NETS_DIR,
    name: str = "intersection",
    corner_radius_m: float | None = None,
    turn_shapes: dict[tuple[str, str], list[tuple[float, float]]] | None = None,
) -> Path:
    """A 4-arm signalised urban intersection at C = (0, 0) with 150 m arms N/E/S/W. Each arm has
    two car lanes per direction (index 1: straight + right, index 2: a left-turn lane), sidewalks
    on every edge and a crossing on every arm (guessed by netconvert), walking areas included.
    ``corner_radius_m`` sets the node's corner radius (a bigger junction); ``turn_shapes``
    gives exact internal-lane shapes for (from edge, to edge) turns (see :func:`turn_arc`).
    Speed limit :data:`ROAD_SPEED_LIMIT_KMH`, signal plan of a 50 km/h design
    (:data:`TLS_OPTIONS`)."""
    directory.mkdir(parents=True, exist_ok=True)
    arms = {"N": (0.0, 150.0), "E": (150.0, 0.0), "S": (0.0, -150.0), "W": (-150.0, 0.0)}
    nodes = ET.Element("nodes")
    _node(nodes, "C", 0.0, 0.0, kind="traffic_light")
    if corner_radius_m is not None:
        nodes[-1].set("radius", _xml_number(corner_radius_m))
    for arm, (x, y) in arms.items():
        _node(nodes, arm, x, y)
    _write_xml(directory / f"{name}.nod.xml", nodes)
    edges = ET.Element("edges")
    for arm in arms:
        _edge(edges, f"{arm}C", arm, "C", lanes=2)
        _edge(edges, f"C{arm}", "C", arm, lanes=2)
    _write_xml(directory / f"{name}.edg.xml", edges)
    order = ["N", "E", "S", "W"]  # clockwise seen from above
    shapes = turn_shapes or {}
    cons = ET.Element("connections")
    for i, arm in enumerate(order):
        straight = order[(i + 2) % 4]
        left = order[(i + 1) % 4]  # coming from N (heading south), east is on the car's left
        right = order[(i + 3) % 4]
        src = f"{arm}C"
        for dst, lane in ((straight, "1"), (right, "1"), (left, "2")):
            attrs = {"from": src, "to": f"C{dst}", "fromLane": lane, "toLane": lane}
            if (src, f"C{dst}") in shapes:
                attrs["shape"] = _shape(shapes[(src, f"C{dst}")])
            ET.SubElement(cons, "connection", attrs)
    _write_xml(directory / f"{name}.con.xml", cons)
    _netccfg(directory / f"{name}.netccfg", name, extra=[("crossings.guess", "true"), *TLS_OPTIONS])
    return directory / f"{name}.netccfg"


def turn_arc(
    start: tuple[float, float], end: tuple[float, float], radius_m: float, left: bool
) -> list[tuple[float, float]]:
    """Internal-lane shape of a 90-degree turn from ``start`` (heading east) to ``end``
    (heading north if ``left``, else south): straight, an exact arc of ``radius_m``, straight."""
    cx = end[0] - radius_m
    cy = start[1] + radius_m if left else start[1] - radius_m
    if cx < start[0] - 1e-9 or (cy > end[1] + 1e-9 if left else cy < end[1] - 1e-9):
        raise NetError(f"turn radius {radius_m} m does not fit the junction")
    deg0 = -90.0 if left else 90.0
    n = round(90.0 / ARC_STEP_DEG)
    arc = [
        (
            cx + radius_m * math.cos(math.radians(deg0 * (1 - i / n))),
            cy + radius_m * math.sin(math.radians(deg0 * (1 - i / n))),
        )
        for i in range(n + 1)
    ]
    return [start, *arc, end]


CPTA_LEFT_RADII_M = (9.0, 11.75, 14.75)
CPTA_RIGHT_RADIUS_M = 8.0
CPTA_CORNER_RADIUS_M = 12.0


def cpta_name(left_radius_m: float) -> str:
    return f"intersection_cpta_r{_xml_number(left_radius_m)}"


def generate_cpta(left_radius_m: float, directory: Path = NETS_DIR) -> Path:
    """The intersection with a 12 m corner radius and exact Euro NCAP CPTA turning paths: the
    left turn W -> N (far side) on ``left_radius_m``, the right turn W -> S (near side) on 8 m.
    Build, read the lane ends, write the arcs as connection shapes, rebuild."""
    import sumolib

    name = cpta_name(left_radius_m)
    write_intersection(directory, name, corner_radius_m=CPTA_CORNER_RADIUS_M)
    build(name, directory, force=True)
    net = sumolib.net.readNet(str(net_path(name, directory)))
    a_left = net.getEdge("WC").getLanes()[2].getShape()[-1]
    b_left = net.getEdge("CN").getLanes()[2].getShape()[0]
    a_right = net.getEdge("WC").getLanes()[1].getShape()[-1]
    b_right = net.getEdge("CS").getLanes()[1].getShape()[0]
    shapes = {
        ("WC", "CN"): turn_arc(a_left, b_left, left_radius_m, left=True),
        ("WC", "CS"): turn_arc(a_right, b_right, CPTA_RIGHT_RADIUS_M, left=False),
    }
    write_intersection(directory, name, CPTA_CORNER_RADIUS_M, turn_shapes=shapes)
    build(name, directory, force=True)
    return net_path(name, directory)


# ----------------------------------------------------------------------------- building


def sources(name: str, directory: Path = NETS_DIR) -> list[Path]:
    """The source files of net ``name`` (those that exist)."""
    return [directory / (name + s) for s in SOURCE_SUFFIXES if (directory / (name + s)).exists()]


def net_path(name: str, directory: Path = NETS_DIR) -> Path:
    return directory / f"{name}.net.xml"


def is_stale(name: str, directory: Path = NETS_DIR) -> bool:
    """True when ``NAME.net.xml`` is missing or older than one of its sources."""
    out = net_path(name, directory)
    srcs = sources(name, directory)
    if not srcs:
        raise NetError(f"net '{name}': no sources in {directory} (expected {name}.netccfg)")
    if not out.exists():
        return True
    built = out.stat().st_mtime_ns
    return any(s.stat().st_mtime_ns > built for s in srcs)


def build(name: str, directory: Path = NETS_DIR, force: bool = False) -> bool:
    """Run netconvert on ``NAME.netccfg`` when the net is stale. Returns True if it was built."""
    if not force and not is_stale(name, directory):
        return False
    cfg = directory / f"{name}.netccfg"
    if not cfg.exists():
        raise NetError(f"net '{name}': missing {cfg}")
    proc = subprocess.run(
        [sumo_binary("netconvert"), "-c", cfg.name],
        cwd=directory,
        capture_output=True,
        text=True,
        check=False,
    )
    if proc.returncode != 0:
        lines = [ln for ln in (proc.stderr + proc.stdout).splitlines() if ln.strip()]
        first = next((ln for ln in lines if ln.startswith("Error")), lines[0] if lines else "")
        raise NetError(f"netconvert failed for net '{name}': {first}")
    return True


def _polyline_length_m(shape: Sequence[tuple[float, float]]) -> float:
    """Geometric length of a polyline [m] (not SUMO's ``length`` attribute)."""
    return float(sum(math.dist(a, b) for a, b in itertools.pairwise(shape)))


def _arc_angle_deg(point: tuple[float, float], radius_m: float) -> float:
    """Arc angle [deg, 0..360) of a point on the curve about (0, -radius_m)."""
    x, y = point
    return math.degrees(math.atan2(x, y + radius_m)) % 360.0


def generate_curve(radius_m: float, directory: Path = NETS_DIR) -> Path:
    """Write and build the curve of ``radius_m`` with the lane-length fix: build once, measure
    the ego car lanes' polylines, write them as the curved edges' ``length=``, rebuild."""
    import sumolib

    name = curve_name(radius_m)
    write_curve(radius_m, directory)
    build(name, directory, force=True)
    net = sumolib.net.readNet(str(net_path(name, directory)))
    shapes = {e: net.getLane(f"{e}_1").getShape() for e in ("C1", "C2")}
    lengths = {e: _polyline_length_m(shape) for e, shape in shapes.items()}
    internal = {}
    for node, (src, dst) in (("X", ("C1", "C2")), ("A", ("C2", "C1"))):
        a = _arc_angle_deg(shapes[src][-1], radius_m)
        b = _arc_angle_deg(shapes[dst][0], radius_m)
        if node == "A":  # wraps through 360 deg
            a, b = (a - 360.0 if a > 180.0 else a), (b if b < 180.0 else b - 360.0)
        internal[node] = (a, b)
    write_curve(radius_m, directory, lane_lengths_m=lengths, internal_arc_deg=internal)
    build(name, directory, force=True)
    return net_path(name, directory)


def generate_defaults(directory: Path = NETS_DIR) -> None:
    """(Re)write the sources of every default net and build them."""
    write_straight(directory)
    write_intersection(directory)
    for name in ("straight", "intersection"):
        build(name, directory, force=True)
    for radius in (5.0, 10.0, 15.0, 20.0):
        generate_curve(radius, directory)
    for radius in CPTA_LEFT_RADII_M:
        generate_cpta(radius, directory)


def build_all(names: Sequence[str] = DEFAULT_NETS, directory: Path = NETS_DIR) -> list[str]:
    """Build every stale net among ``names``; returns the names that were rebuilt."""
    return [n for n in names if build(n, directory)]
