"""FLOW 1x1 'traffic light grid' without lights = two-way-stop intersection (spec section 5), all humans.

usage: /usr/bin/python3 intersection.py build
       /usr/bin/python3 intersection.py run SEED   -> one JSON line
"""
import json
import os
import sys

import common

D = os.path.join(common.HERE, "intersection")
DT = 0.1
HORIZON = 400
IN_EDGES = ["bot0_0", "right0_0", "top0_1", "left1_0"]  # E-bound, N-bound, W-bound, S-bound
EW_IN = ["bot0_0", "top0_1"]


def build():
    nodes = [{"id": "center0", "x": 0, "y": 0, "type": "priority", "radius": 2.9 + 3.3 * 1},
             {"id": "bot_col_short0", "x": 0, "y": -100, "type": "priority"},
             {"id": "top_col_short0", "x": 0, "y": 100, "type": "priority"},
             {"id": "left_row_short0", "x": -100, "y": 0, "type": "priority"},
             {"id": "right_row_short0", "x": 100, "y": 0, "type": "priority"}]
    types = [{"id": "horizontal", "numLanes": 1, "speed": 25},
             {"id": "vertical", "numLanes": 1, "speed": 25}]
    E = [("right0_0", "bot_col_short0", "center0", "vertical"),   # northbound in
         ("right1_0", "center0", "top_col_short0", "vertical"),   # northbound out
         ("left1_0", "top_col_short0", "center0", "vertical"),    # southbound in
         ("left0_0", "center0", "bot_col_short0", "vertical"),    # southbound out
         ("bot0_0", "left_row_short0", "center0", "horizontal"),  # eastbound in
         ("bot0_1", "center0", "right_row_short0", "horizontal"),  # eastbound out
         ("top0_1", "right_row_short0", "center0", "horizontal"),  # westbound in
         ("top0_0", "center0", "left_row_short0", "horizontal")]  # westbound out
    edges = [{"id": i, "type": t, "priority": 78, "from": a, "to": b, "length": 100} for i, a, b, t in E]
    conns = [{"from": a, "to": b, "fromLane": 0, "toLane": 0} for a, b in
             [("right0_0", "right1_0"), ("left1_0", "left0_0"), ("bot0_0", "bot0_1"), ("top0_1", "top0_0")]]
    net = common.build_net(D, "intersection", nodes, edges, conns, types)
    routes = {"routeright0_0_0": ["right0_0", "right1_0"], "routeleft1_0_0": ["left1_0", "left0_0"],
              "routebot0_0_0": ["bot0_0", "bot0_1"], "routetop0_1_0": ["top0_1", "top0_0"]}
    for r in ["right1_0", "left0_0", "bot0_1", "top0_0"]:
        routes["route%s_0" % r] = [r]
    vt = common.idm_vtype("human", decel=7.5, maxSpeed=20)
    flows = []
    k = 0
    for e in ["left1_0", "right0_0"]:  # N/S: HV 1066.67 + RV (as human) 266.67
        for vph in (0.8 * 1000 / 0.75, 0.2 * 1000 / 0.75):
            flows.append({"id": "flow_%d0" % k, "type": "human", "route": "route%s_0" % e, "vehsPerHour": vph,
                          "departLane": "free", "departSpeed": 20, "begin": 1, "end": 86400})
            k += 1
    for e in ["bot0_0", "top0_1"]:
        flows.append({"id": "flow_%d0" % k, "type": "human", "route": "route%s_0" % e, "vehsPerHour": 500,
                      "departLane": "free", "departSpeed": 20, "begin": 1, "end": 86400})
        k += 1
    rou = os.path.join(D, "intersection.rou.xml")
    common.write_routes(rou, [vt], routes, flows)
    common.write_sumocfg(os.path.join(D, "intersection.sumocfg"), net, rou)
    links, req = common.parse_junction_links(net)
    print(json.dumps({"links": links.get("center0"), "request": req.get("center0")}, indent=1))


def run(seed):
    import libsumo as ts
    ts.start(common.flow_sumo_args(os.path.join(D, "intersection.sumocfg"), DT, seed))
    for k, e in enumerate(IN_EDGES):  # one initial HV per incoming edge at 6 m, speed 0
        ts.vehicle.add("human_%d" % k, "route%s_0" % e, typeID="human", departLane="0",
                       departPos="6", departSpeed="0")

    def after_step():
        for v in ts.simulation.getDepartedIDList():
            ts.vehicle.setSpeedMode(v, 25)
            ts.vehicle.setLaneChangeMode(v, 512)
        ids = ts.vehicle.getIDList()
        sp = [ts.vehicle.getSpeed(v) for v in ids]
        return ids, sp

    ts.simulationStep()  # FLOW reset step
    after_step()
    means, arrived = [], 0
    for _ in range(HORIZON):
        ts.simulationStep()
        arrived += ts.simulation.getArrivedNumber()
        ids, sp = after_step()
        if sp:
            means.append(sum(sp) / len(sp))
    stop01, stop0, onedge = {}, {}, {}
    for e in IN_EDGES:
        vs = ts.edge.getLastStepVehicleIDs(e)
        onedge[e] = len(vs)
        stop01[e] = sum(1 for v in vs if ts.vehicle.getSpeed(v) < 0.1)
        stop0[e] = sum(1 for v in vs if ts.vehicle.getSpeed(v) == 0.0)
    crossed_ew = {}
    ts.close()
    return {"scenario": "intersection", "seed": seed, "mean_speed": sum(means) / len(means),
            "stopped_lt0.1_end": stop01, "stopped_eq0_end": stop0, "veh_on_in_edge_end": onedge,
            "arrived": arrived}


if __name__ == "__main__":
    if sys.argv[1] == "build":
        build()
    else:
        print(json.dumps(run(int(sys.argv[2]))))
