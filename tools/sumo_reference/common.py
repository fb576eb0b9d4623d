"""Shared helpers: write FLOW-style XML inputs, run netconvert, drive SUMO via libsumo.

Run with /usr/bin/python3 (SUMO_HOME=/usr/share/sumo is set here if missing).
"""
import os
import subprocess
import sys
import time
from xml.sax.saxutils import quoteattr

os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
sys.path.append("/usr/share/sumo/tools")

HERE = os.path.dirname(os.path.abspath(__file__))


def _el(tag, attrs):
    return "    <%s %s/>" % (tag, " ".join("%s=%s" % (k, quoteattr(str(v))) for k, v in attrs.items()))


def write_xml(path, root, elems):
    """elems: list of (tag, attrdict)."""
    with open(path, "w") as f:
        f.write("<?xml version='1.0' encoding='UTF-8'?>\n<%s>\n" % root)
        for tag, attrs in elems:
            f.write(_el(tag, attrs) + "\n")
        f.write("</%s>\n" % root)


def build_net(d, name, nodes, edges, connections=None, types=None):
    """Write nod/edg/(typ)/(con) files and call netconvert exactly like FLOW
    (netconvert -c cfg with no-internal-links=false, no-turnarounds=true)."""
    os.makedirs(d, exist_ok=True)
    write_xml(os.path.join(d, name + ".nod.xml"), "nodes", [("node", n) for n in nodes])
    write_xml(os.path.join(d, name + ".edg.xml"), "edges", [("edge", e) for e in edges])
    inputs = ['<node-files value="%s.nod.xml"/>' % name, '<edge-files value="%s.edg.xml"/>' % name]
    if types:
        write_xml(os.path.join(d, name + ".typ.xml"), "types", [("type", t) for t in types])
        inputs.append('<type-files value="%s.typ.xml"/>' % name)
    if connections is not None:
        write_xml(os.path.join(d, name + ".con.xml"), "connections", [("connection", c) for c in connections])
        inputs.append('<connection-files value="%s.con.xml"/>' % name)
    with open(os.path.join(d, name + ".netccfg"), "w") as f:
        f.write("<configuration>\n  <input>\n    %s\n  </input>\n"
                "  <output>\n    <output-file value=\"%s.net.xml\"/>\n  </output>\n"
                "  <processing>\n    <no-internal-links value=\"false\"/>\n"
                "    <no-turnarounds value=\"true\"/>\n  </processing>\n</configuration>\n"
                % ("\n    ".join(inputs), name))
    subprocess.check_call(["netconvert", "-c", name + ".netccfg", "--no-internal-links=false"],
                          cwd=d, stdout=subprocess.DEVNULL)
    return os.path.join(d, name + ".net.xml")


def write_routes(path, vtypes, routes, flows):
    """vtypes: list of attr dicts; routes: dict id->edge list; flows: list of attr dicts."""
    elems = [("vType", v) for v in vtypes]
    elems += [("route", {"id": rid, "edges": " ".join(e)}) for rid, e in routes.items()]
    elems += [("flow", fl) for fl in flows]
    write_xml(path, "routes", elems)


def write_sumocfg(path, net, rou, end=None):
    with open(path, "w") as f:
        f.write("<configuration>\n  <input>\n    <net-file value=\"%s\"/>\n"
                "    <route-files value=\"%s\"/>\n  </input>\n" % (os.path.basename(net), os.path.basename(rou)))
        if end is not None:
            f.write("  <time>\n    <end value=\"%s\"/>\n  </time>\n" % end)
        f.write("</configuration>\n")


def flow_sumo_args(cfg, dt, seed, no_warnings=False):
    """SUMO options FLOW passes (flow/core/kernel/simulation/traci.py), minus GUI-only ones."""
    a = ["sumo", "-c", cfg, "--step-length", str(dt), "--no-step-log",
         "--time-to-teleport", "-1", "--collision.check-junctions", "true",
         "--seed", str(seed)]
    if no_warnings:
        a += ["--no-warnings", "true"]
    return a


def idm_vtype(vid, **over):
    """FLOW SumoCarFollowingParams defaults + SumoLaneChangeParams defaults as FLOW writes them."""
    t = {"id": vid, "accel": 2.6, "decel": 4.5, "sigma": 0.5, "tau": 1.0, "minGap": 2.5,
         "maxSpeed": 30, "speedFactor": 1.0, "speedDev": 0.1, "impatience": 0.5,
         "carFollowModel": "IDM", "laneChangeModel": "LC2013"}
    t.update(over)
    return t


def parse_junction_links(net):
    """Return {junction_id: [(from_lane, to_lane, state, dir)]} from the net.xml connections."""
    import xml.etree.ElementTree as ET
    r = ET.parse(net).getroot()
    out = {}
    for c in r.findall("connection"):
        if c.get("from", "").startswith(":"):
            continue
        via = c.get("via")
        out.setdefault(via.split("_")[0][1:] if via else "?", []).append(
            ("%s_%s" % (c.get("from"), c.get("fromLane")), "%s_%s" % (c.get("to"), c.get("toLane")),
             c.get("state"), c.get("dir")))
    req = {}
    for j in r.findall("junction"):
        if j.get("type") == "internal":
            continue
        rs = [(q.get("index"), q.get("response"), q.get("foes"), q.get("cont")) for q in j.findall("request")]
        if rs:
            req[j.get("id")] = (j.get("type"), rs)
    return out, req
