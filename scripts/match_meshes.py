#!/usr/bin/env python3
"""Compares two meshes vdbmesh wrote, whatever their node and element numbering.

Usage: scripts/match_meshes.py OLD NEW     (both .inp decks or both .vtu files)

Nodes are matched by their coordinates (the exact decimal text vdbmesh writes); nodes whose
coordinates differ (moved by the relaxation, say) are then matched through the elements that
hold them: an element of OLD with one unmatched node and one of NEW with the same type and the
same matched nodes in the same places pair their unmatched nodes, again and again until no pair
is left. Elements are then matched by type and connectivity (node order included); node and
element sets, surfaces (element, face), boundary conditions and keyword options that name a node
(REF NODE=, ROT NODE=) are compared through the matches, sets as sets; every other line as text.
Nodes in no element (a rigid plate's reference nodes) are paired when each is the only member
of a node set of one name in both. In a .vtu, an element's cell data and a node's point data
count as part of it; the XML outside the data is compared as text, without the offsets.

Prints one summary line and, where they are not the same mesh, the first differences. Exit 0:
the same mesh up to numbering (nodes matched through elements or one-node sets may sit at
other coordinates: the line says how many and how far); 1: another difference; 2: bad usage or a file it cannot read.
"""
import re
import struct
import sys
import zlib

NODE_OPTIONS = re.compile(r"((?:REF|ROT) NODE=)(\d+)", re.IGNORECASE)


class Deck:
    def __init__(self, path):
        self.nodes = {}  # id -> coordinate text tuple
        self.elements = {}  # id -> (type, node ids)
        self.node_sets, self.element_sets, self.surfaces = {}, {}, {}
        self.equations = []  # [(node, dof, coefficient text), ...] per *EQUATION
        self.other = []  # (kind, line): text lines, boundary lines (node id first), options
        self.read(path)

    def read(self, path):
        section, name, pending, element_set = None, None, None, None
        with open(path, encoding="ascii") as f:
            for raw in f:
                line = raw.rstrip("\n")
                if line.startswith("**"):
                    self.other.append(("text", line))
                    continue
                if line.startswith("*"):
                    pending = None
                    section, name = self.keyword(line)
                    if section == "element":
                        found = re.search(r"ELSET\s*=\s*([^,\s]+)", line, re.IGNORECASE)
                        element_set = found.group(1) if found else None
                    continue
                if section == "node":
                    fields = line.split(",")
                    self.nodes[int(fields[0])] = tuple(x.strip() for x in fields[1:4])
                    if name:
                        self.node_sets.setdefault(name, set()).add(int(fields[0]))
                elif section == "element":
                    ids = [int(x) for x in line.split(",") if x.strip()]
                    if pending is None:
                        pending = [ids[0], ids[1:]]
                    else:
                        pending[1].extend(ids)
                    if not line.rstrip().endswith(","):  # no continuation line follows
                        self.elements[pending[0]] = (name, tuple(pending[1]))
                        if element_set:
                            self.element_sets.setdefault(element_set, set()).add(pending[0])
                        pending = None
                elif section in ("nset", "elset", "nset-generate", "elset-generate"):
                    # Members are ids or the names of other sets, kept as text.
                    ids = [int(x) if x.strip().isdigit() else x.strip() for x in line.split(",") if x.strip()]
                    if section.endswith("generate"):
                        ids = list(range(ids[0], ids[1] + 1, ids[2] if len(ids) > 2 else 1))
                    target = self.node_sets if section.startswith("nset") else self.element_sets
                    target.setdefault(name, set()).update(ids)
                elif section == "surface":
                    element, face = (x.strip() for x in line.split(","))
                    self.surfaces.setdefault(name, set()).add((int(element), face))
                elif section == "equation":
                    fields = [x.strip() for x in line.split(",") if x.strip()]
                    if pending is None:
                        pending = [int(fields[0]), []]
                        continue
                    pending[1].extend(fields)
                    if len(pending[1]) >= 3 * pending[0]:
                        t = pending[1]
                        self.equations.append([(int(t[i]), t[i + 1], t[i + 2]) for i in range(0, len(t), 3)])
                        pending = None
                elif section == "boundary" and re.match(r"\s*\d+\s*,", line):
                    self.other.append(("boundary", line))
                else:
                    self.other.append(("text", line))

    def keyword(self, line):
        upper = line.upper()
        option = lambda key: re.search(key + r"\s*=\s*([^,\s]+)", upper)
        if upper.startswith("*NODE") and not upper.startswith("*NODE PRINT") and not upper.startswith("*NODE FILE"):
            self.other.append(("text", line))
            n = option("NSET")
            return "node", n.group(1) if n else None
        if upper.startswith("*ELEMENT"):
            self.other.append(("text", line))
            return "element", option("TYPE").group(1)
        if upper.startswith("*NSET") or upper.startswith("*ELSET"):
            kind = "nset" if upper.startswith("*NSET") else "elset"
            self.other.append(("text", line))
            return kind + ("-generate" if "GENERATE" in upper else ""), option(kind.upper()).group(1)
        if upper.startswith("*SURFACE") and "TYPE=ELEMENT" in upper.replace(" ", ""):
            self.other.append(("text", line))
            return "surface", option("NAME").group(1)
        self.other.append(("option" if NODE_OPTIONS.search(line) else "text", line))
        if upper.startswith("*BOUNDARY") or upper.startswith("*CLOAD"):
            return "boundary", None
        if upper.startswith("*EQUATION"):
            return "equation", None
        return "other", None


class Vtu:
    TYPES = {"Float64": "d", "Float32": "f", "UInt8": "B", "Int8": "b", "UInt32": "I",
             "Int32": "i", "UInt64": "Q", "Int64": "q", "UInt16": "H", "Int16": "h"}

    def __init__(self, path):
        data = open(path, "rb").read()
        start = data.index(b"<AppendedData")
        head = data[:start].decode("ascii")
        blob = data[data.index(b"_", start) + 1:]
        compressed = "vtkZLibDataCompressor" in head
        arrays = {}
        for tag in re.finditer(r"<DataArray ([^>]*)/>", head):
            attrs = dict(re.findall(r'(\w+)="([^"]*)"', tag.group(1)))
            raw = self.block(blob, int(attrs["offset"]), compressed)
            code = self.TYPES[attrs["type"]]
            values = struct.unpack("<%d%s" % (len(raw) // struct.calcsize(code), code), raw)
            arrays[attrs.get("Name", "Points")] = (values, int(attrs.get("NumberOfComponents", "1")))
        section = lambda name: re.search(r"<%s>(.*?)</%s>" % (name, name), head, re.S)
        names = lambda name: re.findall(r'Name="([^"]*)"', section(name).group(1)) if section(name) else []
        points, _ = arrays.pop("Points")
        point_data = [arrays[n] for n in names("PointData")]
        self.nodes = {}
        for i in range(len(points) // 3):
            extra = tuple(tuple(v[c * i:c * i + c]) for v, c in point_data)
            self.nodes[i + 1] = tuple(repr(x) for x in points[3 * i:3 * i + 3]) + extra
        connectivity, offsets, types = (arrays[n][0] for n in ("connectivity", "offsets", "types"))
        cell_data = [(n, arrays[n]) for n in names("CellData")]
        self.elements = {}
        for e in range(len(types)):
            begin = offsets[e - 1] if e else 0
            key = (types[e],) + tuple((n, tuple(v[c * e:c * e + c])) for n, (v, c) in cell_data)
            self.elements[e + 1] = (key, tuple(v + 1 for v in connectivity[begin:offsets[e]]))
        self.node_sets, self.element_sets, self.surfaces = {}, {}, {}
        self.equations = []
        self.other = [("text", l) for l in re.sub(r' offset="\d+"', "", head).splitlines()]

    @staticmethod
    def block(blob, at, compressed):
        if not compressed:
            (size,) = struct.unpack_from("<Q", blob, at)
            return blob[at + 8:at + 8 + size]
        blocks, _, _ = struct.unpack_from("<3Q", blob, at)
        sizes = struct.unpack_from("<%dQ" % blocks, blob, at + 24)
        out, pos = [], at + 24 + 8 * blocks
        for size in sizes:
            out.append(zlib.decompress(blob[pos:pos + size]))
            pos += size
        return b"".join(out)


def match_nodes(old, new):
    by_position = {}
    for i, p in new.nodes.items():
        by_position.setdefault(p, []).append(i)
    mapping = {}
    for i, p in old.nodes.items():
        candidates = by_position.get(p)
        if candidates and len(candidates) == 1:
            mapping[i] = candidates[0]
    by_coordinates = len(mapping)
    # Nodes that moved: an element whose matched nodes (at least one) find exactly one element of
    # the same type on the other side pairs its unmatched nodes place by place; again and again,
    # until no new pair is found. A node offered two partners is left for a later round.
    while True:
        matched_new = set(mapping.values())
        keys = {}
        for etype, nodes in new.elements.values():
            free = tuple(k for k, v in enumerate(nodes) if v not in matched_new)
            if free and len(free) < len(nodes):
                key = (etype, tuple(-1 if k in free else v for k, v in enumerate(nodes)))
                keys.setdefault(key, []).append(nodes)
        found = {}
        for etype, nodes in old.elements.values():
            free = tuple(k for k, v in enumerate(nodes) if v not in mapping)
            if not free or len(free) == len(nodes):
                continue
            hit = keys.get((etype, tuple(-1 if k in free else mapping[v] for k, v in enumerate(nodes))))
            if hit and len(hit) == 1:
                for k in free:
                    found.setdefault(nodes[k], set()).add(hit[0][k])
        taken = set()
        for a, bs in found.items():
            b = next(iter(bs))
            if len(bs) == 1 and b not in taken and b not in matched_new:
                mapping[a] = b
                taken.add(b)
        if not taken:
            break
    # Nodes in no element: the only member of a node set of the same name on both sides.
    matched_new = set(mapping.values())
    for name, members in old.node_sets.items():
        other = new.node_sets.get(name, set())
        if len(members) == 1 and len(other) == 1:
            a, b = next(iter(members)), next(iter(other))
            if a not in mapping and b not in matched_new and isinstance(a, int):
                mapping[a] = b
                matched_new.add(b)
    return mapping, by_coordinates


def distance(p, q):
    return sum((float(a) - float(b)) ** 2 for a, b in zip(p, q)) ** 0.5


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    reader = Vtu if sys.argv[1].endswith(".vtu") else Deck
    try:
        old, new = reader(sys.argv[1]), reader(sys.argv[2])
    except (OSError, ValueError, IndexError, AttributeError, KeyError, struct.error, zlib.error) as e:
        print(f"match_meshes: cannot read the decks: {e}", file=sys.stderr)
        return 2
    node_map, by_coordinates = match_nodes(old, new)
    moved = [distance(old.nodes[a][:3], new.nodes[b][:3]) for a, b in node_map.items() if old.nodes[a] != new.nodes[b]]
    new_elements = {}
    for i, e in new.elements.items():
        new_elements.setdefault(e, []).append(i)
    element_map = {}
    for i, (etype, nodes) in old.elements.items():
        if all(v in node_map for v in nodes):
            hit = new_elements.get((etype, tuple(node_map[v] for v in nodes)))
            if hit and len(hit) == 1:
                element_map[i] = hit[0]
    problems = []
    if len(old.nodes) != len(new.nodes) or len(node_map) != len(old.nodes):
        problems.append(f"nodes: {len(old.nodes)} old, {len(new.nodes)} new, {len(node_map)} matched")
    if len(old.elements) != len(new.elements) or len(element_map) != len(old.elements):
        problems.append(f"elements: {len(old.elements)} old, {len(new.elements)} new, {len(element_map)} matched")
    mapped = lambda ids, m: {i if isinstance(i, str) else m.get(i, -1 - i) for i in ids}
    for what, a, b, m in (("node set", old.node_sets, new.node_sets, node_map),
                          ("element set", old.element_sets, new.element_sets, element_map)):
        for name in sorted(set(a) | set(b)):
            if mapped(a.get(name, set()), m) != b.get(name, set()):
                problems.append(f"{what} {name} differs")
    for name in sorted(set(old.surfaces) | set(new.surfaces)):
        a = {(element_map.get(e, -1 - e), face) for e, face in old.surfaces.get(name, set())}
        if a != new.surfaces.get(name, set()):
            problems.append(f"surface {name} differs")

    # Equations: the dependent term first, the others in any order; the equations in any order.
    canonical = lambda eq: (eq[0], tuple(sorted(eq[1:])))
    a_eq = sorted(canonical([(node_map.get(n, -1), d, c) for n, d, c in eq]) for eq in old.equations)
    if a_eq != sorted(canonical(eq) for eq in new.equations):
        problems.append(f"equations differ ({len(old.equations)} old, {len(new.equations)} new)")

    def through_map(kind, line):
        if kind == "boundary":
            head, rest = line.split(",", 1)
            return f"{node_map.get(int(head), -1)},{rest}"
        if kind == "option":
            return NODE_OPTIONS.sub(lambda g: g.group(1) + str(node_map.get(int(g.group(2)), -1)), line)
        return line

    # Boundary lines follow the node ids: compared as a sorted block between two keywords.
    def blocks(lines):
        out, run = [], []
        for kind, line in lines:
            if kind == "boundary":
                run.append(line)
                continue
            out.extend(sorted(run))
            run = []
            out.append(line)
        return out + sorted(run)

    a_lines = blocks([(k, through_map(k, l)) for k, l in old.other])
    b_lines = blocks(new.other)
    if a_lines != b_lines:
        first = next((i for i, (x, y) in enumerate(zip(a_lines, b_lines)) if x != y), min(len(a_lines), len(b_lines)))
        show = lambda lines: lines[first][:120] if first < len(lines) else "(end)"
        problems.append(f"other lines differ from line {first} of them: old '{show(a_lines)}', new '{show(b_lines)}'")
    largest = max(moved) if moved else 0.0
    print(f"{len(old.nodes)} nodes ({by_coordinates} by coordinates, {len(moved)} at other "
          f"coordinates, up to {largest:.3g} mm off), {len(old.elements)} elements "
          f"({len(element_map)} matched): "
          + ("the same mesh up to numbering" if not problems else "; ".join(problems[:6])))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
