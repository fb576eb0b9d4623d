"""FLOW fork's two-ramp merge (spec section 6), all vehicles SUMO-IDM humans.

usage: /usr/bin/python3 merge.py build
       /usr/bin/python3 merge.py run F M SEED   -> one JSON line
"""
import json
import math
import os
import sys

import common

D = os.path.join(common.HERE, "merge")
DT = 0.5
HORIZON = 750
C45 = math.cos(math.pi / 4)


def build():
    nodes = [
        {"id": "inflow_highway", "x": -100, "y": 0},
        {"id": "left", "x": 0, "y": 0},
        {"id": "top_merge", "x": 150, "y": 0, "radius": 10},
        {"id": "center", "x": 350, "y": 0, "radius": 10},
        {"id": "right", "x": 450, "y": 0},
        {"id": "inflow_merge_bottom", "x": round(350 - 150 * C45, 2), "y": round(-150 * C45, 2)},
        {"id": "bottom", "x": round(350 - 50 * C45, 2), "y": round(-50 * C45, 2)},
        {"id": "inflow_merge_top", "x": round(150 - 150 * C45, 2), "y": round(150 * C45, 2)},
        {"id": "top", "x": round(150 - 50 * C45, 2), "y": round(50 * C45, 2)},
    ]
    types = [{"id": "highwayType", "numLanes": 1, "speed": 30},
             {"id": "mergeType", "numLanes": 1, "speed": 30}]
    e = [("inflow_highway", "inflow_highway", "left", 100, "highwayType"),
         ("left", "left", "top_merge", 150, "highwayType"),
         ("top_merge", "top_merge", "center", 200, "highwayType"),
         ("center", "center", "right", 100, "highwayType"),
         ("inflow_merge_top", "inflow_merge_top", "top", 100, "mergeType"),
         ("top", "top", "top_merge", 50, "mergeType"),
         ("inflow_merge_bottom", "inflow_merge_bottom", "bottom", 100, "mergeType"),
         ("bottom", "bottom", "center", 50, "mergeType")]
    edges = [{"id": i, "type": t, "from": a, "to": b, "length": L} for i, a, b, L, t in e]
    net = common.build_net(D, "merge", nodes, edges, None, types)
    routes = {
        "routeinflow_highway_0": ["inflow_highway", "left", "top_merge", "center"],
        "routeleft_0": ["left", "top_merge", "center"],
        "routetop_merge_0": ["top_merge", "center"],
        "routecenter_0": ["center"],
        "routeinflow_merge_top_0": ["inflow_merge_top", "top", "top_merge"],  # fork quirk: ends at top_merge
        "routetop_0": ["top", "top_merge"],
        "routeinflow_merge_bottom_0": ["inflow_merge_bottom", "bottom", "center"],
        "routebottom_0": ["bottom", "center"],
    }
    for F, M in [(1100, 200), (1300, 100), (1300, 200), (1500, 200), (1500, 300)]:
        flows = [
            {"id": "flow_00", "type": "human", "route": "routeinflow_highway_0", "vehsPerHour": 0.9 * F,
             "departLane": "random", "departSpeed": 10, "begin": 1, "end": 86400},
            {"id": "flow_10", "type": "human", "route": "routeinflow_highway_0", "vehsPerHour": 0.1 * F,
             "departLane": "random", "departSpeed": 10, "begin": 1, "end": 86400},  # RV flow, human vType
            {"id": "flow_20", "type": "human", "route": "routeinflow_merge_bottom_0", "vehsPerHour": M,
             "departLane": "free", "departSpeed": 7.5, "begin": 1, "end": 86400},
            {"id": "flow_30", "type": "human", "route": "routeinflow_merge_top_0", "vehsPerHour": M,
             "departLane": "free", "departSpeed": 7.5, "begin": 1, "end": 86400},
        ]
        rou = os.path.join(D, "merge_%d_%d.rou.xml" % (F, M))
        common.write_routes(rou, [common.idm_vtype("human")], routes, flows)
        common.write_sumocfg(os.path.join(D, "merge_%d_%d.sumocfg" % (F, M)), net, rou)
    print(net)


def run(F, M, seed):
    import libsumo as ts
    ts.start(common.flow_sumo_args(os.path.join(D, "merge_%d_%d.sumocfg" % (F, M)), DT, seed))
    # 5 initial HVs, FLOW 'uniform' placement on the fork's edge-start table (approximate positions)
    for k, (e, pos) in enumerate([("inflow_highway", 0.0), ("left", 70.0), ("top_merge", 67.0),
                                  ("top", 37.0), ("bottom", 7.0)]):
        ts.vehicle.add("human_%d" % k, "route%s_0" % e, typeID="human", departLane="0",
                       departPos=str(pos), departSpeed="0")

    def after_step():
        for v in ts.simulation.getDepartedIDList():
            ts.vehicle.setSpeedMode(v, 9)
            ts.vehicle.setLaneChangeMode(v, 512)
        ids = ts.vehicle.getIDList()
        sp = [ts.vehicle.getSpeed(v) for v in ids]
        return ts.simulation.getArrivedNumber(), (sum(sp) / len(sp) if sp else None), sp

    ts.simulationStep()  # FLOW reset step
    after_step()
    arrived, means, minsp = [], [], []
    for _ in range(HORIZON):
        ts.simulationStep()
        n, m, sp = after_step()
        arrived.append(n)
        if m is not None:
            means.append(m)
            minsp.append(min(sp))
    dep = None
    ts.close()
    return {"scenario": "merge", "F": F, "M": M, "seed": seed,
            "mean_speed": sum(means) / len(means),
            "arrived": sum(arrived), "outflow_vph": sum(arrived) * 3600.0 / (HORIZON * DT),
            "min_speed_over_run": min(minsp)}


if __name__ == "__main__":
    if sys.argv[1] == "build":
        build()
    else:
        print(json.dumps(run(int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]))))
